// depict-view: the studio's older name. `depict-view MESH [options]` is `depict studio MESH
// [options]`; its `--screenshot OUT.png` (save the first picture and exit) is the studio's
// `--exec "screenshot OUT.png; quit"`.
#include <string>
#include <vector>

#include "cli.h"

int main(int argc, char** argv) {
    std::vector<std::string> args = {"studio"};
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--screenshot" && i + 1 < argc) {
            args.push_back("--exec");
            args.push_back("screenshot " + std::string(argv[++i]) + "; quit");
        } else {
            args.push_back(a);
        }
    }
    return depict::cli::run(args);
}
