// Image reading on real photographs from Debian packages (opencv-doc, python3-skimage).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <glm/common.hpp>

#include "depict/core/error.h"
#include "depict/core/file.h"
#include "depict/image/io.h"
#include "helpers.h"

namespace depict::image {
namespace {

TEST(ImageIoData, ReadsOpencvJpeg) {
    DEPICT_REQUIRE_DATA(file, "deb/usr/share/doc/opencv-doc/examples/data/starry_night.jpg");
    Image img = read_image(file);
    EXPECT_EQ(img.width(), 752);  // as its JFIF header says (file(1): 752x600)
    EXPECT_EQ(img.height(), 600);
    EXPECT_EQ(img.source_channels(), 3);
    // A painting: not constant, alpha opaque.
    float lo = 1, hi = 0;
    for (const auto& p : img.pixels()) {
        lo = std::min(lo, p.g);
        hi = std::max(hi, p.g);
        ASSERT_EQ(p.a, 1.0f);
    }
    EXPECT_LT(lo, 0.05f);
    EXPECT_GT(hi, 0.5f);
}

TEST(ImageIoData, TruncatedJpegIsAnInputError) {
    DEPICT_REQUIRE_DATA(file, "deb/usr/share/doc/opencv-doc/examples/data/starry_night.jpg");
    std::string bytes = read_file(file);
    EXPECT_THROW(decode_image(bytes.substr(0, bytes.size() / 2), "cut.jpg"), InputError);
    EXPECT_THROW(decode_image(bytes.substr(0, 100), "cut.jpg"), InputError);
}

TEST(ImageIoData, ReadsSkimagePngs) {
    DEPICT_REQUIRE_DATA(dir, "deb/usr/lib/python3/dist-packages/skimage/data");
    int read = 0;
    for (const auto& e : std::filesystem::directory_iterator(dir)) {
        if (e.path().extension() != ".png") continue;
        Image img = read_image(e.path());
        // The size the file's own IHDR chunk declares (bytes 16–23, big-endian), read here.
        const std::string bytes = read_file(e.path());
        ASSERT_GT(bytes.size(), 24u) << e.path();
        auto be32 = [&](std::size_t at) {
            std::uint32_t v = 0;
            for (std::size_t k = 0; k < 4; ++k)
                v = (v << 8) | static_cast<unsigned char>(bytes[at + k]);
            return static_cast<int>(v);
        };
        EXPECT_EQ(img.width(), be32(16)) << e.path();
        EXPECT_EQ(img.height(), be32(20)) << e.path();
        // Values in range, and a picture rather than one flat colour.
        glm::vec4 lo(1e9f), hi(-1e9f);
        for (std::size_t i = 0; i < img.pixel_count(); ++i)
            lo = glm::min(lo, img.data()[i]), hi = glm::max(hi, img.data()[i]);
        EXPECT_GE(std::min({lo.r, lo.g, lo.b, lo.a}), 0.0f) << e.path();
        EXPECT_LE(std::max({hi.r, hi.g, hi.b, hi.a}), 1.0f) << e.path();
        EXPECT_GT(hi.r + hi.g + hi.b - lo.r - lo.g - lo.b, 0.1f) << e.path();
        ++read;
    }
    EXPECT_GT(read, 3);
}

}  // namespace
}  // namespace depict::image
