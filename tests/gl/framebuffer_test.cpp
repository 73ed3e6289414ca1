#include "depict/gl/framebuffer.h"

#include <epoxy/gl.h>
#include <gtest/gtest.h>

#include "depict/core/error.h"
#include "depict/gl/context.h"
#include "depict/gl/program.h"

namespace depict::gl {
namespace {

// A full-screen triangle writing a different value to each of three targets; the third depends
// on the pixel position so the readback orientation can be checked.
const std::map<std::string, std::string> kSources = {
    {"fs.vert",
     "#version 450 core\nvoid main() {\n  vec2 p = vec2((gl_VertexID << 1) & 2, gl_VertexID & 2);\n"
     "  gl_Position = vec4(p * 2.0 - 1.0, 0.5, 1.0);\n}\n"},
    {"mrt.frag",
     "#version 450 core\nlayout(location = 0) out vec4 a;\nlayout(location = 1) out vec4 b;\n"
     "layout(location = 2) out vec4 c;\nvoid main() {\n  a = vec4(1.0, 0.0, 0.0, 1.0);\n"
     "  b = vec4(0.25, 0.5, 0.75, 1.0);\n  c = vec4(gl_FragCoord.xy, 0.0, 1.0);\n}\n"}};

void draw_fullscreen_triangle(const Program& p) {
    GLuint vao;
    glCreateVertexArrays(1, &vao);
    glBindVertexArray(vao);
    p.use();
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glDeleteVertexArrays(1, &vao);
}

TEST(Framebuffer, SeveralColourTargetsReadBackTopDown) {
    headless_context();
    Program p({"fs.vert", "mrt.frag"}, kSources);
    Framebuffer fb(8, 6, {GL_RGBA32F, GL_RGBA16F, GL_RGBA32F});
    fb.bind();
    for (int i = 0; i < 3; ++i) fb.clear(i, glm::vec4(0.0f));
    fb.clear_depth();
    glEnable(GL_DEPTH_TEST);  // depth is only written with the test on
    glDepthFunc(GL_ALWAYS);
    draw_fullscreen_triangle(p);
    image::Image a = fb.read(0), b = fb.read(1), c = fb.read(2);
    EXPECT_EQ(a.at(3, 3), glm::vec4(1, 0, 0, 1));
    EXPECT_EQ(b.at(7, 5), glm::vec4(0.25f, 0.5f, 0.75f, 1.0f));
    // Image row 0 is the top: OpenGL's window y = height - 0.5 there.
    EXPECT_FLOAT_EQ(c.at(2, 0).x, 2.5f);
    EXPECT_FLOAT_EQ(c.at(2, 0).y, 5.5f);
    EXPECT_FLOAT_EQ(c.at(2, 5).y, 0.5f);
    auto depth = fb.read_depth();
    EXPECT_NEAR(depth[0], 0.75f, 1e-6f);  // z = 0.5 in NDC → window depth 0.75
}

TEST(Framebuffer, MultisampleResolvesToTheSameFlatColour) {
    headless_context();
    Program p({"fs.vert", "mrt.frag"}, kSources);
    Framebuffer ms(16, 16, {GL_RGBA32F, GL_RGBA32F, GL_RGBA32F}, true, 4);
    Framebuffer single(16, 16, {GL_RGBA32F, GL_RGBA32F, GL_RGBA32F});
    EXPECT_GT(ms.samples(), 1);
    ms.bind();
    for (int i = 0; i < 3; ++i) ms.clear(i, glm::vec4(0.0f));
    draw_fullscreen_triangle(p);
    ms.resolve(single);
    EXPECT_EQ(single.read(1).at(9, 9), glm::vec4(0.25f, 0.5f, 0.75f, 1.0f));
    EXPECT_THROW(ms.read(0), GlError);
}

TEST(Framebuffer, AbsurdSizeIsAGlError) {
    headless_context();
    EXPECT_THROW(Framebuffer(1 << 20, 4, {GL_RGBA32F}), GlError);
}

}  // namespace
}  // namespace depict::gl
