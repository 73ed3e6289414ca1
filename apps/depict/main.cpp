// depict: the command-line tool. One file per verb (cmd_<verb>.cpp); this file only hands the
// arguments over.
#include <string>
#include <vector>

#include "cli.h"

int main(int argc, char** argv) {
    std::vector<std::string> args(argv + 1, argv + argc);
    return depict::cli::run(args);
}
