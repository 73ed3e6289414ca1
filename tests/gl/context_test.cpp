#include "depict/gl/context.h"

#include <epoxy/gl.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "depict/core/error.h"
#include "depict/gl/program.h"
#include "depict/gl/shader_source.h"

namespace depict::gl {
namespace {

TEST(HeadlessContext, IsOpenGl45Core) {
    Context& ctx = headless_context();
    EXPECT_GE(epoxy_gl_version(), 45);
    GLint mask = 0;
    glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &mask);
    EXPECT_TRUE(mask & GL_CONTEXT_CORE_PROFILE_BIT);
    EXPECT_FALSE(ctx.renderer().empty());
    EXPECT_EQ(ctx.platform().rfind("egl-", 0), 0u);
}

TEST(Program, CompileErrorNamesTheShaderFileAndLine) {
    headless_context();
    std::map<std::string, std::string> src = {
        {"ok.vert", "#version 450 core\nvoid main() { gl_Position = vec4(0.0); }\n"},
        {"broken.frag",
         "#version 450 core\n#include \"common/helper.glsl\"\nout vec4 o;\nvoid main() {\n  o = "
         "vec4(undefined_thing);\n}\n"},
        {"common/helper.glsl", "float helper() { return 1.0; }\n"},
        {"bad_include.frag",
         "#version 450 core\n#include \"common/oops.glsl\"\nout vec4 o;\nvoid main() { o = "
         "vec4(oops()); }\n"},
        {"common/oops.glsl", "float oops() {\n  return nothing_here;\n}\n"}};
    try {
        Program p({"ok.vert", "broken.frag"}, src);
        FAIL() << "compiled";
    } catch (const GlError& e) {
        EXPECT_NE(std::string(e.what()).find("shaders/broken.frag:5:"), std::string::npos)
            << e.what();
    }
    try {
        Program p({"ok.vert", "bad_include.frag"}, src);
        FAIL() << "compiled";
    } catch (const GlError& e) {
        EXPECT_NE(std::string(e.what()).find("shaders/common/oops.glsl:2:"), std::string::npos)
            << e.what();
    }
}

// Every stage under shaders/ (listed from the source tree, so a new file is compiled here
// too) links into a program: each .frag with its own .vert, else mesh.vert; each .comp alone;
// and with every variant define the renderers set.
TEST(Program, EveryEmbeddedShaderAndVariantCompiles) {
    headless_context();
    const std::filesystem::path dir = std::filesystem::path(DEPICT_SOURCE_DIR) / "shaders";
    std::set<std::string> stages, compiled;
    for (const auto& e : std::filesystem::directory_iterator(dir))
        if (e.is_regular_file()) stages.insert(e.path().filename().string());
    ASSERT_GE(stages.size(), 10u);
    const auto& sources = embedded_shader_sources();
    auto link = [&](const std::vector<std::string>& files, const std::string& defines = "") {
        SCOPED_TRACE(files.back() + " " + defines);
        EXPECT_NO_THROW(Program(files, sources, defines));
        compiled.insert(files.begin(), files.end());
    };
    for (const std::string& f : stages) {
        const std::string stem = f.substr(0, f.rfind('.')), ext = f.substr(f.rfind('.'));
        if (ext == ".comp") link({f});
        // mesh.vert passes the pattern frames to pattern.frag only when asked to.
        const std::string needs = f == "pattern.frag" ? "#define PATTERN_FRAMES 1\n" : "";
        if (ext == ".frag")
            link({stages.count(stem + ".vert") ? stem + ".vert" : "mesh.vert", f}, needs);
    }
    for (int shading = 0; shading < 3; ++shading)  // Lambert, toon, Phong
        link({"mesh.vert", "toon.frag"}, "#define TOON_SHADING " + std::to_string(shading) + "\n");
    for (int kind = 0; kind < 3; ++kind)  // halftone, hatching, paper; blended, grained
        for (int blend = 0; blend < 2; ++blend)
            for (int grain = 0; grain < 2; ++grain)
                link({"mesh.vert", "pattern.frag"},
                     "#define PATTERN_KIND " + std::to_string(kind) + "\n#define PATTERN_BLEND " +
                         std::to_string(blend) + "\n#define PATTERN_GRAIN " +
                         std::to_string(grain) + "\n#define PATTERN_FRAMES 1\n");
    for (int brush = 0; brush < 5; ++brush)
        link({"painterly_stroke.vert", "painterly_stroke.frag"},
             "#define BRUSH " + std::to_string(brush) + "\n#define SEGMENTS 8\n");
    for (int map = 0; map < 8; ++map)  // every detail map code, its exponent, folded or not
        for (int fold = 0; fold < 2; ++fold)
            link({"xtoon.vert", "xtoon.frag"},
                 "#define XT_LAYERS 1\n#define XT_MAP0 " + std::to_string(map) +
                     "\n#define XT_EXP0 " + std::to_string(fold) + "\n#define XT_LOCAL0 0\n"
                     "#define XT_LEXP0 0\n#define XT_FOLD0 " + std::to_string(fold) +
                     "\n#define XT_SHAPE0 " + std::to_string(map % 3) + "\n#define XT_BLEND0 0\n"
                     "#define XT_NEEDS_ATTRIBUTE " + std::to_string(map == 6) +
                     "\n#define XT_NEEDS_MOTION " + std::to_string(map == 5) +
                     "\n#define XT_NEEDS_IMAGE " + std::to_string(map == 7) + "\n");
    EXPECT_EQ(compiled, stages);
}

}  // namespace
}  // namespace depict::gl
