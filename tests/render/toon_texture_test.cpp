// Texture operators of render/toon/toon_texture on known ramps.
#include "depict/render/toon/toon_texture.h"

#include <gtest/gtest.h>

#include "depict/core/error.h"

namespace depict::render {
namespace {

image::Image build(const std::string& json) { return build_toon_texture_file(json, "t.json"); }

const char* kTwoBands = R"("base": {"ramp": [[0, 0, 0], [1, 1, 1]], "thresholds": [0.5]})";

TEST(ToonTexture, TopRowIsTheBaseRampAndSizeIsAsAsked) {
    image::Image t = build(std::string(R"({"width": 64, "height": 8, )") + kTwoBands +
                           R"(, "operators": [{"op": "blur", "amount": 0.2}]})");
    ASSERT_EQ(t.width(), 64);
    ASSERT_EQ(t.height(), 8);
    EXPECT_EQ(t.at(10, 0).r, 0.0f);  // D = 1: no blur yet
    EXPECT_EQ(t.at(40, 0).r, 1.0f);
    // D = 0: blurred, so the step is soft, and the mean is kept.
    EXPECT_GT(t.at(30, 7).r, 0.2f);
    EXPECT_LT(t.at(30, 7).r, 0.8f);
    float mean = 0;
    for (int x = 0; x < 64; ++x) mean += t.at(x, 7).r;
    EXPECT_NEAR(mean / 64, 0.5f, 0.02f);
}

TEST(ToonTexture, ShiftMovesTheStepTowardTheDarkEnd) {
    image::Image t = build(std::string(R"({"width": 100, "height": 11, )") + kTwoBands +
                           R"(, "operators": [{"op": "shift", "amount": 0.3}]})");
    auto step = [&](int y) {
        int x = 0;
        while (x < 100 && t.at(x, y).r < 0.5f) ++x;
        return x;
    };
    EXPECT_EQ(step(0), 50);
    EXPECT_NEAR(step(10), 20, 1);  // D = 0: moved by 0.3 of the width
    EXPECT_NEAR(step(5), 35, 1);   // D = 0.5: half way
}

TEST(ToonTexture, DesaturateContrastAlphaTintAtFullStrength) {
    image::Image d = build(R"({"width": 16, "height": 3, "base": {"ramp": ["#ff0000"]},
                              "operators": [{"op": "desaturate", "amount": 1}]})");
    glm::vec4 grey = d.at(5, 2);
    EXPECT_NEAR(grey.r, grey.g, 1e-6f);
    EXPECT_NEAR(grey.r, 0.2126f, 1e-4f);  // the luminance of linear red
    image::Image c = build(std::string(R"({"width": 16, "height": 3, )") + kTwoBands +
                           R"(, "operators": [{"op": "contrast", "amount": 1}]})");
    EXPECT_NEAR(c.at(2, 2).r, 0.5f, 1e-5f);  // converged to the mean colour
    EXPECT_NEAR(c.at(14, 2).r, 0.5f, 1e-5f);
    image::Image a =
        build(std::string(R"({"width": 100, "height": 3, )") + kTwoBands +
              R"(, "operators": [{"op": "alpha", "amount": 1, "tones": [0.6, 1], "feather": 0}]})");
    EXPECT_EQ(a.at(80, 2).a, 0.0f);
    EXPECT_EQ(a.at(20, 2).a, 1.0f);  // outside the tone range
    EXPECT_EQ(a.at(80, 0).a, 1.0f);  // D = 1
    image::Image w = build(std::string(R"({"width": 16, "height": 3, )") + kTwoBands +
                           R"(, "operators": [{"op": "tint", "color": "#ffffff", "amount": 1}]})");
    EXPECT_EQ(w.at(1, 2).r, 1.0f);
}

TEST(ToonTexture, ToneDependentOnsetChangesMiddleTonesFirst) {
    // Alpha fades for middle tones from D = 1 to 0.5, for the rest only from 0.5 to 0.
    image::Image t = build(std::string(R"({"width": 90, "height": 11, )") + kTwoBands + R"(,
        "operators": [{"op": "alpha", "amount": 1, "tones": "middle", "feather": 0, "from": 1, "to": 0.5},
                      {"op": "alpha", "amount": 1, "from": 0.5, "to": 0}]})");
    EXPECT_EQ(t.at(45, 5).a, 0.0f);  // middle tone at D = 0.5: gone
    EXPECT_EQ(t.at(5, 5).a, 1.0f);   // dark tone at D = 0.5: untouched
    EXPECT_EQ(t.at(5, 10).a, 0.0f);  // and gone at D = 0
}

TEST(ToonTexture, RampsInterpolateFromFirstToLast) {
    image::Image t = build(R"({"width": 8, "height": 5, "base": {"ramp": ["#000000"]},
        "operators": [{"op": "ramps", "transition": "linear",
                       "ramps": [{"ramp": [[0, 0, 0]]}, {"ramp": [[1, 1, 1]]}]}]})");
    EXPECT_EQ(t.at(3, 0).r, 0.0f);
    EXPECT_NEAR(t.at(3, 2).r, 0.5f, 1e-6f);
    EXPECT_EQ(t.at(3, 4).r, 1.0f);
}

TEST(ToonTexture, EveryBuiltinSpecBuilds) {
    for (const auto& [file, text] : builtin_toon_texture_specs()) {
        image::Image t = build_toon_texture_file(text, file);
        EXPECT_EQ(t.width(), 256) << file;
        for (const auto& p : t.pixels()) {
            ASSERT_TRUE(p.r >= 0 && p.r <= 1 && p.a >= 0 && p.a <= 1) << file;
        }
    }
    EXPECT_GE(builtin_toon_texture_specs().size(), 12u);
}

TEST(ToonTexture, ErrorsNameTheJsonPath) {
    auto error = [](const std::string& json) -> std::string {
        try {
            build_toon_texture_file(json, "t.json");
        } catch (const InputError& e) {
            return e.what();
        }
        return "";
    };
    EXPECT_NE(error(R"({"width": 16})").find("base: a texture needs a base ramp"),
              std::string::npos);
    EXPECT_NE(error(R"({"base": {"ramp": ["#000"]}, "operators": [{"op": "smudge"}]})")
                  .find("operators[0].op"),
              std::string::npos);
    EXPECT_NE(error(R"({"base": {"ramp": ["#000"]}, "operators": [{"op": "blur", "amount": 3}]})")
                  .find("operators[0].amount: must be in [0, 1], got 3"),
              std::string::npos);
    EXPECT_NE(
        error(R"({"base": {"ramp": ["#000"]}, "operators": [{"op": "alpha", "tones": "dim"}]})")
            .find("operators[0].tones"),
        std::string::npos);
    EXPECT_NE(
        error(
            R"({"base": {"ramp": ["#000"]}, "operators": [{"op": "ramps", "ramps": [{"ramp": ["#000"]}]}]})")
            .find("operators[0].ramps: needs at least two"),
        std::string::npos);
    EXPECT_NE(error(R"({"base": "/no/such.png"})").find("base:"), std::string::npos);
}

}  // namespace
}  // namespace depict::render
