#include "depict/image/io.h"

#include <stb/stb_image.h>
#include <stb/stb_image_write.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>

#include "depict/color/spaces.h"
#include "depict/core/error.h"
#include "depict/core/file.h"
#include "depict/core/parallel.h"

namespace depict::image {
namespace {

const std::array<float, 256>& decode_table() {
    static const std::array<float, 256> table = [] {
        std::array<float, 256> t{};
        for (int i = 0; i < 256; ++i)
            t[static_cast<std::size_t>(i)] = static_cast<float>(color::srgb_to_linear(i / 255.0));
        return t;
    }();
    return table;
}

// thresholds[k] is the linear value at which the correctly rounded sRGB code becomes k + 1.
const std::array<float, 255>& encode_thresholds() {
    static const std::array<float, 255> table = [] {
        std::array<float, 255> t{};
        for (int k = 0; k < 255; ++k)
            t[static_cast<std::size_t>(k)] =
                static_cast<float>(color::srgb_to_linear((k + 0.5) / 255.0));
        return t;
    }();
    return table;
}

bool is_png(std::string_view b) {
    return b.size() >= 8 && static_cast<unsigned char>(b[0]) == 0x89 && b.substr(1, 3) == "PNG";
}
bool is_jpeg(std::string_view b) {
    return b.size() >= 3 && static_cast<unsigned char>(b[0]) == 0xFF &&
           static_cast<unsigned char>(b[1]) == 0xD8 && static_cast<unsigned char>(b[2]) == 0xFF;
}

// stb_image decodes a JPEG cut short without complaint (the missing scans come out grey):
// require the end-of-image marker near the end of the data.
bool jpeg_has_end_marker(std::string_view b) {
    std::size_t from = b.size() > 65536 ? b.size() - 65536 : 2;
    for (std::size_t i = b.size() - 1; i > from; --i)
        if (static_cast<unsigned char>(b[i]) == 0xD9 && static_cast<unsigned char>(b[i - 1]) == 0xFF)
            return true;
    return false;
}

}  // namespace

float srgb8_to_linear(unsigned char v) { return decode_table()[v]; }

unsigned char linear_to_srgb8(float v) {
    if (!(v > 0.0f)) return 0;  // also maps NaN to 0
    const auto& t = encode_thresholds();
    return static_cast<unsigned char>(std::upper_bound(t.begin(), t.end(), v) - t.begin());
}

Image decode_image(std::string_view bytes, const std::string& name) {
    if (bytes.empty()) throw InputError(name, 0, "empty file (0 bytes), not an image");
    if (!is_png(bytes) && !is_jpeg(bytes))
        throw InputError(name, 0, "not a PNG or JPEG image (unrecognised signature)");
    if (bytes.size() > static_cast<std::size_t>(INT32_MAX))
        throw InputError(name, 0, "image file too large");
    const auto* data = reinterpret_cast<const stbi_uc*>(bytes.data());
    const int len = static_cast<int>(bytes.size());
    int w = 0, h = 0, channels = 0;
    if (!stbi_info_from_memory(data, len, &w, &h, &channels))
        throw InputError(name, 0,
                         std::string("corrupt image header: ") + stbi_failure_reason());
    if (w <= 0 || h <= 0 || w > kMaxDimension || h > kMaxDimension ||
        static_cast<long long>(w) * h > kMaxPixels)
        throw InputError(name, 0,
                         "image is " + std::to_string(w) + "x" + std::to_string(h) +
                             ", over the limit of " + std::to_string(kMaxPixels) + " pixels");
    if (is_jpeg(bytes) && !jpeg_has_end_marker(bytes))
        throw InputError(name, 0, "truncated JPEG (no end-of-image marker)");

    Image img(w, h);
    img.set_source_channels(channels);
    const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
    const bool wide = stbi_is_16_bit_from_memory(data, len) != 0;
    img.set_source_bits(wide ? 16 : 8);
    int got_w = 0, got_h = 0, got_c = 0;
    if (wide) {
        std::unique_ptr<stbi_us, void (*)(void*)> px(
            stbi_load_16_from_memory(data, len, &got_w, &got_h, &got_c, 4), stbi_image_free);
        if (!px) throw InputError(name, 0, std::string("corrupt image: ") + stbi_failure_reason());
        parallel_for(0, n, [&](std::size_t i) {
            const stbi_us* p = px.get() + 4 * i;
            img.data()[i] = glm::vec4(static_cast<float>(color::srgb_to_linear(p[0] / 65535.0)),
                                      static_cast<float>(color::srgb_to_linear(p[1] / 65535.0)),
                                      static_cast<float>(color::srgb_to_linear(p[2] / 65535.0)),
                                      p[3] / 65535.0f);
        }, 4096);
    } else {
        std::unique_ptr<stbi_uc, void (*)(void*)> px(
            stbi_load_from_memory(data, len, &got_w, &got_h, &got_c, 4), stbi_image_free);
        if (!px) throw InputError(name, 0, std::string("corrupt image: ") + stbi_failure_reason());
        const auto& t = decode_table();
        parallel_for(0, n, [&](std::size_t i) {
            const stbi_uc* p = px.get() + 4 * i;
            img.data()[i] = glm::vec4(t[p[0]], t[p[1]], t[p[2]], p[3] / 255.0f);
        }, 4096);
    }
    return img;
}

Image read_image(const std::filesystem::path& path) {
    return decode_image(read_file(path, std::uintmax_t{1} << 30), path.string());
}

std::string encode_png(const Image& img) {
    if (img.empty()) throw InputError("cannot write an empty image");
    const std::size_t n = img.pixel_count();
    std::vector<unsigned char> px(4 * n);
    parallel_for(0, n, [&](std::size_t i) {
        const glm::vec4& p = img.data()[i];
        px[4 * i + 0] = linear_to_srgb8(p.r);
        px[4 * i + 1] = linear_to_srgb8(p.g);
        px[4 * i + 2] = linear_to_srgb8(p.b);
        px[4 * i + 3] = static_cast<unsigned char>(
            std::lround(std::clamp(std::isnan(p.a) ? 0.0f : p.a, 0.0f, 1.0f) * 255.0f));
    }, 4096);
    std::string out;
    auto sink = [](void* ctx, void* data, int size) {
        static_cast<std::string*>(ctx)->append(static_cast<const char*>(data),
                                               static_cast<std::size_t>(size));
    };
    if (!stbi_write_png_to_func(sink, &out, img.width(), img.height(), 4, px.data(),
                                img.width() * 4))
        throw IoError("PNG encoding failed");
    return out;
}

void write_png(const std::filesystem::path& path, const Image& img) {
    write_file_atomic(path, encode_png(img));
}

}  // namespace depict::image
