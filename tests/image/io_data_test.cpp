// Image reading on real photographs from Debian packages (opencv-doc, python3-skimage).
#include <gtest/gtest.h>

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
        EXPECT_GT(img.width(), 0) << e.path();
        ++read;
    }
    EXPECT_GT(read, 3);
}

}  // namespace
}  // namespace depict::image
