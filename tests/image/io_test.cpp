#include "depict/image/io.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>
#include <zlib.h>

#include <cmath>
#include <random>

#include "depict/color/spaces.h"
#include "depict/core/error.h"
#include "helpers.h"

namespace depict::image {
namespace {

TEST(ImageIo, EverySrgbCodeSurvivesARoundTrip) {
    Image img(256, 1);
    for (int x = 0; x < 256; ++x) {
        float v = srgb8_to_linear(static_cast<unsigned char>(x));
        img.at(x, 0) = glm::vec4(v, v, 1.0f - v, static_cast<float>(x) / 255.0f);
    }
    Image back = decode_image(encode_png(img), "mem");
    ASSERT_EQ(back.width(), 256);
    for (int x = 0; x < 256; ++x) {
        EXPECT_EQ(linear_to_srgb8(back.at(x, 0).r), x);
        EXPECT_NEAR(back.at(x, 0).a, x / 255.0f, 1e-6f);
    }
}

TEST(ImageIo, EncodingRoundsCorrectly) {
    // The 8-bit code is the sRGB value times 255, rounded to nearest.
    for (double s : {0.0, 0.2, 0.5, 0.501, 0.75, 0.999, 1.0}) {
        float lin = static_cast<float>(color::srgb_to_linear(s));
        EXPECT_EQ(linear_to_srgb8(lin), static_cast<int>(std::lround(s * 255))) << s;
    }
    EXPECT_EQ(linear_to_srgb8(-1.0f), 0);
    EXPECT_EQ(linear_to_srgb8(7.0f), 255);
    EXPECT_EQ(linear_to_srgb8(std::nanf("")), 0);
}

TEST(ImageIo, EncodingIsDeterministic) {
    Image img(64, 32, glm::vec4(0.2f, 0.4f, 0.6f, 1.0f));
    img.at(3, 4) = glm::vec4(1.0f);
    EXPECT_EQ(encode_png(img), encode_png(img));
}

// The PNG's chunks checked by zlib itself, independently of depict's reader (stb_image does
// not check the stream's Adler-32): every chunk's CRC, and the IDAT stream — deflated in bands
// of rows on several workers and joined — inflated by zlib's uncompress() (which checks the
// zlib header and the Adler-32 of the whole) to exactly one filter byte (0–4) and the row's
// samples per row. The bytes do not depend on the number of threads.
TEST(ImageIo, PngStreamIsOneValidZlibStreamWhateverTheThreads) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    for (const auto& [w, h, opaque] : {std::tuple{300, 517, true}, std::tuple{129, 130, false},
                                       std::tuple{7, 1, true}, std::tuple{64, 64, false}}) {
        Image img(w, h);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x)  // flat bands, gradients and noise
                img.at(x, y) = (y / 40) % 3 == 0 ? glm::vec4(0.3f, 0.5f, 0.7f, 1.0f)
                               : (y / 40) % 3 == 1
                                   ? glm::vec4(x / float(w), y / float(h), 0.2f, 1.0f)
                                   : glm::vec4(u(rng), u(rng), u(rng), 1.0f);
        if (!opaque) img.at(0, 0).a = 0.5f;
        const std::string png = encode_png(img);
        {
            tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
            EXPECT_EQ(encode_png(img), png) << "other bytes on one thread";
        }
        ASSERT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n"));
        std::string idat;
        std::size_t at = 8;
        auto be32 = [&](std::size_t i) {
            return (uint32_t(uint8_t(png[i])) << 24) | (uint32_t(uint8_t(png[i + 1])) << 16) |
                   (uint32_t(uint8_t(png[i + 2])) << 8) | uint32_t(uint8_t(png[i + 3]));
        };
        while (at + 12 <= png.size()) {
            const uint32_t len = be32(at);
            const std::string type = png.substr(at + 4, 4);
            ASSERT_LE(at + 12 + len, png.size());
            const auto* body = reinterpret_cast<const Bytef*>(png.data() + at + 4);
            EXPECT_EQ(crc32(0L, body, 4 + len), be32(at + 8 + len)) << type << " CRC";
            if (type == "IDAT") idat += png.substr(at + 8, len);
            at += 12 + len;
        }
        EXPECT_EQ(at, png.size());
        const std::size_t stride = static_cast<std::size_t>(w) * (opaque ? 3 : 4);
        std::vector<Bytef> raw(static_cast<std::size_t>(h) * (stride + 1) + 1);
        uLongf n = raw.size();
        ASSERT_EQ(uncompress(raw.data(), &n, reinterpret_cast<const Bytef*>(idat.data()),
                             static_cast<uLong>(idat.size())),
                  Z_OK)
            << w << "x" << h;
        ASSERT_EQ(n, static_cast<std::size_t>(h) * (stride + 1));
        for (int y = 0; y < h; ++y) ASSERT_LE(raw[static_cast<std::size_t>(y) * (stride + 1)], 4);
        // And the samples are the picture's (stb_image reading the same file).
        const Image back = decode_image(png, "mem");
        EXPECT_EQ(linear_to_srgb8(back.at(w - 1, h - 1).g),
                  linear_to_srgb8(img.at(w - 1, h - 1).g));
    }
}

TEST(ImageIo, ReadsGreyGreyAlphaAndSixteenBitPng) {
    // Grey 8-bit: value 128 → linear srgb_to_linear(128/255) in all three channels.
    Image g = decode_image(test::encode_png_raw(2, 1, 1, 8, {0, 128}), "grey.png");
    EXPECT_EQ(g.source_channels(), 1);
    EXPECT_FLOAT_EQ(g.at(1, 0).g, srgb8_to_linear(128));
    EXPECT_FLOAT_EQ(g.at(1, 0).a, 1.0f);
    // Grey + alpha.
    Image ga = decode_image(test::encode_png_raw(1, 1, 2, 8, {255, 51}), "ga.png");
    EXPECT_EQ(ga.source_channels(), 2);
    EXPECT_FLOAT_EQ(ga.at(0, 0).r, 1.0f);
    EXPECT_NEAR(ga.at(0, 0).a, 0.2f, 1e-6f);
    // 16-bit RGBA keeps precision finer than 8 bits.
    Image w = decode_image(test::encode_png_raw(1, 1, 4, 16, {32768, 0, 65535, 32768}), "w.png");
    EXPECT_EQ(w.source_bits(), 16);
    EXPECT_NEAR(w.at(0, 0).r, color::srgb_to_linear(32768 / 65535.0), 1e-6);
    EXPECT_NEAR(w.at(0, 0).a, 32768 / 65535.0, 1e-6);
    // 16-bit grey.
    Image g16 = decode_image(test::encode_png_raw(1, 1, 1, 16, {1000}), "g16.png");
    EXPECT_NEAR(g16.at(0, 0).b, color::srgb_to_linear(1000 / 65535.0), 1e-7);
}

TEST(ImageIo, RejectsBadData) {
    EXPECT_THROW(decode_image("", "empty.png"), InputError);
    EXPECT_THROW(decode_image("hello, I am text", "text.png"), InputError);
    std::string png =
        test::encode_png_raw(64, 64, 3, 8, std::vector<std::uint16_t>(64 * 64 * 3, 7));
    EXPECT_THROW(decode_image(png.substr(0, png.size() / 2), "half.png"), InputError);
    EXPECT_THROW(decode_image(png.substr(0, 20), "header.png"), InputError);
    // Random bytes after a PNG signature.
    std::string junk = "\x89PNG\r\n\x1a\n";
    for (int i = 0; i < 500; ++i) junk += static_cast<char>((i * 7919) & 0xFF);
    EXPECT_THROW(decode_image(junk, "junk.png"), InputError);
}

TEST(ImageIo, RejectsAbsurdSizesBeforeDecoding) {
    // A valid header claiming 100000 × 100000 pixels.
    std::string png = test::encode_png_raw(1, 1, 3, 8, {1, 2, 3});
    std::string big = png;
    auto put = [&](std::size_t at, std::uint32_t v) {
        for (int i = 0; i < 4; ++i) big[at + i] = static_cast<char>((v >> (24 - 8 * i)) & 0xFF);
    };
    put(16, 100000);
    put(20, 100000);
    try {
        decode_image(big, "bomb.png");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_EQ(e.file(), "bomb.png");
    }
}

TEST(ImageIo, ErrorsNameTheFile) {
    test::TempDir dir;
    test::write_text(dir / "notes.png", "not an image");
    try {
        read_image(dir / "notes.png");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("notes.png"), std::string::npos);
    }
    EXPECT_THROW(read_image(dir / "missing.png"), InputError);
}

TEST(ImageIo, WritePngIsAtomicAndReadable) {
    test::TempDir dir;
    Image img(5, 3, glm::vec4(0.5f, 0.25f, 0.125f, 1.0f));
    write_png(dir / "a.png", img);
    Image back = read_image(dir / "a.png");
    EXPECT_EQ(back.width(), 5);
    EXPECT_EQ(back.height(), 3);
    EXPECT_LT(test::fraction_different(img, back, 0.01f), 1e-9);
    EXPECT_THROW(write_png(dir / "nope/a.png", img), InputError);
    EXPECT_THROW(encode_png(Image()), InputError);
}

}  // namespace
}  // namespace depict::image
