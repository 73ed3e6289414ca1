#include "depict/gl/shader_source.h"

#include <gtest/gtest.h>

#include "depict/core/error.h"

namespace depict::gl {
namespace {

TEST(ShaderSource, EmbedsTheShaderFolder) {
    const auto& s = embedded_shader_sources();
    ASSERT_TRUE(s.count("toon.frag"));
    ASSERT_TRUE(s.count("common/lighting.glsl"));
    EXPECT_EQ(s.at("toon.frag").rfind("#version 450 core", 0), 0u);
}

TEST(ShaderSource, IncludesOnceWithLineDirectives) {
    std::map<std::string, std::string> src = {
        {"main.frag",
         "#version 450 core\n#include \"a.glsl\"\n#include \"a.glsl\"\nvoid main() {}\n"},
        {"a.glsl", "float a() { return 1.0; }\n"}};
    PreprocessedSource p = preprocess("main.frag", src);
    ASSERT_EQ(p.files.size(), 2u);
    EXPECT_EQ(p.files[1], "a.glsl");
    EXPECT_EQ(p.text.rfind("#version 450 core\n", 0), 0u);
    // Included once, and the main file resumes at its line 3, then 4.
    EXPECT_EQ(p.text.find("float a()"), p.text.rfind("float a()"));
    EXPECT_NE(p.text.find("#line 1 1\nfloat a()"), std::string::npos);
    EXPECT_NE(p.text.find("#line 4 0\nvoid main"), std::string::npos);
}

TEST(ShaderSource, MissingIncludeAndCyclesAreErrors) {
    std::map<std::string, std::string> missing = {
        {"m.frag", "#version 450 core\n#include \"x.glsl\"\n"}};
    EXPECT_THROW(preprocess("m.frag", missing), GlError);
    std::map<std::string, std::string> cycle = {
        {"m.frag", "#version 450 core\n#include \"a.glsl\"\n"},
        {"a.glsl", "#include \"b.glsl\"\n"},
        {"b.glsl", "#include \"a.glsl\"\n"}};
    EXPECT_THROW(preprocess("m.frag", cycle), GlError);
}

TEST(ShaderSource, InfoLogsPointAtFileAndLine) {
    std::vector<std::string> files = {"toon.frag", "common/lighting.glsl"};
    EXPECT_EQ(map_info_log("0:12(5): error: `x' undeclared\n", files),
              "shaders/toon.frag:12: error: `x' undeclared\n");
    EXPECT_EQ(map_info_log("1(7) : error C1008: undefined variable \"y\"\n", files),
              "shaders/common/lighting.glsl:7: error C1008: undefined variable \"y\"\n");
}

}  // namespace
}  // namespace depict::gl
