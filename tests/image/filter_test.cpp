#include "depict/image/filter.h"

#include <gtest/gtest.h>

#include <cmath>

#include "depict/core/error.h"

namespace depict::image {
namespace {

Image impulse(int w, int h) {
    Image img(w, h, glm::vec4(0.0f));
    img.at(w / 2, h / 2) = glm::vec4(1.0f);
    return img;
}

double sum_r(const Image& img) {
    double s = 0;
    for (const auto& p : img.pixels()) s += p.r;
    return s;
}

TEST(BoxBlur, ImpulseSpreadsEvenlyOverTheWindow) {
    Image out = box_blur(impulse(21, 21), 2);
    EXPECT_NEAR(sum_r(out), 1.0, 1e-5);
    EXPECT_NEAR(out.at(10, 10).r, 1.0f / 25.0f, 1e-6f);
    EXPECT_NEAR(out.at(12, 8).r, 1.0f / 25.0f, 1e-6f);
    EXPECT_EQ(out.at(13, 10).r, 0.0f);
    EXPECT_THROW(box_blur(out, -1), InputError);
}

TEST(BoxBlur, ConstantImageStaysConstantAtTheEdges) {
    Image out = box_blur(Image(9, 7, glm::vec4(0.3f)), 3);
    for (const auto& p : out.pixels()) ASSERT_NEAR(p.g, 0.3f, 1e-6f);
}

TEST(GaussianBlur, ImpulseHasTheRequestedVariance) {
    const float sigma = 2.5f;
    Image out = gaussian_blur(impulse(41, 41), sigma);
    double sum = 0, var_x = 0;
    for (int y = 0; y < 41; ++y)
        for (int x = 0; x < 41; ++x) {
            double v = out.at(x, y).r;
            sum += v;
            var_x += v * (x - 20) * (x - 20);
        }
    EXPECT_NEAR(sum, 1.0, 1e-5);
    EXPECT_NEAR(var_x / sum, sigma * sigma, 0.05);
    // Separable and isotropic: symmetric about both axes.
    EXPECT_NEAR(out.at(17, 20).r, out.at(20, 17).r, 1e-7f);
}

TEST(Resize, ConstantStaysConstantAndGradientsStayLinear) {
    for (auto f : {ResampleFilter::Nearest, ResampleFilter::Box, ResampleFilter::Triangle,
                   ResampleFilter::Lanczos3}) {
        Image c = resize(Image(37, 23, glm::vec4(0.6f)), 11, 50, f);
        ASSERT_EQ(c.width(), 11);
        ASSERT_EQ(c.height(), 50);
        for (const auto& p : c.pixels()) ASSERT_NEAR(p.r, 0.6f, 1e-5f);
    }
    Image g(64, 1);
    for (int x = 0; x < 64; ++x) g.at(x, 0) = glm::vec4(static_cast<float>(x) + 0.5f);
    Image half = resize(g, 32, 1, ResampleFilter::Triangle);
    // Pixel i of the result covers input pixels 2i, 2i+1: centre value 2i + 1 (away from edges).
    for (int x = 2; x < 30; ++x) EXPECT_NEAR(half.at(x, 0).r, 2.0f * x + 1.0f, 1e-3f);
}

TEST(Resize, DownsamplingAveragesACheckerboard) {
    Image cb(64, 64);
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) cb.at(x, y) = glm::vec4(static_cast<float>((x + y) % 2));
    Image small = resize(cb, 8, 8, ResampleFilter::Box);
    for (const auto& p : small.pixels()) EXPECT_NEAR(p.r, 0.5f, 1e-5f);
    EXPECT_THROW(resize(cb, 0, 8), InputError);
}

}  // namespace
}  // namespace depict::image
