// Drawing primitives: coverage adds up to the shape's area, colours blend "over".
#include "depict/image/draw.h"

#include <gtest/gtest.h>

#include <cmath>
#include <utility>

namespace depict::image {
namespace {

double total_alpha(const Image& img) {
    double s = 0;
    for (const auto& p : img.pixels()) s += p.a;
    return s;
}

TEST(Draw, DiscCoverageMatchesItsArea) {
    for (float r : {3.0f, 7.5f, 20.0f}) {
        Image img(64, 64, glm::vec4(0));
        fill_disc(img, glm::vec2(32.3f, 31.7f), r, glm::vec4(1));
        EXPECT_NEAR(total_alpha(img), 3.14159265 * r * r, 0.02 * 3.14159265 * r * r + 2) << r;
    }
}

TEST(Draw, RectangleCoverageIsExact) {
    Image img(20, 20, glm::vec4(0));
    fill_rect(img, glm::vec2(2.25f, 3.5f), glm::vec2(10.75f, 8.0f), glm::vec4(1));
    EXPECT_NEAR(total_alpha(img), 8.5 * 4.5, 1e-4);
}

TEST(Draw, LineCoverageIsLengthTimesWidth) {
    Image img(100, 40, glm::vec4(0));
    draw_line(img, glm::vec2(10, 20), glm::vec2(90, 20), 3.0f, glm::vec4(1));
    // Round caps add a disc of the width's diameter.
    EXPECT_NEAR(total_alpha(img), 80 * 3 + 3.14159265 * 2.25, 6.0);
}

TEST(Draw, BlendingIsOverInLinearLight) {
    Image img(1, 1, glm::vec4(0, 0, 1, 1));
    blend_pixel(img, 0, 0, glm::vec4(1, 0, 0, 0.25f));
    EXPECT_NEAR(img.at(0, 0).r, 0.25f, 1e-6);
    EXPECT_NEAR(img.at(0, 0).b, 0.75f, 1e-6);
    EXPECT_NEAR(img.at(0, 0).a, 1.0f, 1e-6);
    const glm::vec4 before = img.at(0, 0);
    for (auto [x, y] : {std::pair{5, 5}, std::pair{-1, 0}, std::pair{0, -1}, std::pair{1, 0},
                        std::pair{0, 1}})
        blend_pixel(img, x, y, glm::vec4(1));  // outside: ignored, the image unchanged
    EXPECT_EQ(img.at(0, 0), before);
    EXPECT_EQ(img.width(), 1);
    EXPECT_EQ(img.height(), 1);
}

}  // namespace
}  // namespace depict::image
