// `depict studio` in a build without GLFW or Dear ImGui: the verb exists and says what it needs.
#include <memory>

#include "../cli.h"
#include "depict/core/error.h"

namespace depict::cli {

Verb add_studio(CLI::App& app, Common& common) {
    CLI::App* sub = app.add_subcommand(
        "studio", "Design a style live (not in this build: it needs GLFW and libimgui-dev)");
    sub->allow_extras();
    add_common(*sub, common);
    return {sub, []() -> int {
                throw GlError(
                    "depict studio is not in this build: install libglfw3-dev and libimgui-dev "
                    "(scripts/install-deps.sh) and build again");
            }};
}

}  // namespace depict::cli
