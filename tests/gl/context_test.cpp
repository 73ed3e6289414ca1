#include "depict/gl/context.h"

#include <epoxy/gl.h>
#include <gtest/gtest.h>

#include "depict/core/error.h"
#include "depict/gl/program.h"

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

TEST(Program, EmbeddedShadersCompile) {
    headless_context();
    EXPECT_NO_THROW(Program({"mesh.vert", "toon.frag"}));
}

}  // namespace
}  // namespace depict::gl
