#include "depict/image/io.h"

#include <stb/stb_image.h>
#include <zlib.h>

#include <algorithm>
#include <array>
#include <atomic>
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
        if (static_cast<unsigned char>(b[i]) == 0xD9 &&
            static_cast<unsigned char>(b[i - 1]) == 0xFF)
            return true;
    return false;
}

}  // namespace

float srgb8_to_linear(unsigned char v) { return decode_table()[v]; }

namespace {
// Code of the cell start for 4096 equal cells of [0, 1]. Thresholds between codes are at least
// 1/(255·12.92) apart, wider than a cell, so from the cell's code at most one step up remains.
constexpr int kEncodeCells = 4096;
const std::array<unsigned char, kEncodeCells + 1>& encode_cells() {
    static const std::array<unsigned char, kEncodeCells + 1> table = [] {
        std::array<unsigned char, kEncodeCells + 1> t{};
        const auto& thr = encode_thresholds();
        for (int i = 0; i <= kEncodeCells; ++i) {
            float v = static_cast<float>(i) / kEncodeCells;
            t[static_cast<std::size_t>(i)] = static_cast<unsigned char>(
                std::upper_bound(thr.begin(), thr.end(), v) - thr.begin());
        }
        return t;
    }();
    return table;
}
}  // namespace

namespace {
inline unsigned char encode_srgb8(float v, const std::array<unsigned char, kEncodeCells + 1>& cells,
                                  const std::array<float, 255>& thr) {
    if (!(v > 0.0f)) return 0;  // also maps NaN to 0
    if (v >= 1.0f) return 255;
    unsigned code = cells[static_cast<std::size_t>(v * kEncodeCells)];
    while (code < 255 && v >= thr[code]) ++code;
    return static_cast<unsigned char>(code);
}
}  // namespace

unsigned char linear_to_srgb8(float v) {
    return encode_srgb8(v, encode_cells(), encode_thresholds());
}

void to_srgb8_rgba(const Image& img, unsigned char* out) {
    const auto& cells = encode_cells();
    const auto& thr = encode_thresholds();
    const glm::vec4* px = img.data();
    for (std::size_t i = 0; i < img.pixel_count(); ++i, out += 4) {
        out[0] = encode_srgb8(px[i].r, cells, thr);
        out[1] = encode_srgb8(px[i].g, cells, thr);
        out[2] = encode_srgb8(px[i].b, cells, thr);
        const float a = px[i].a >= 0.0f ? std::min(px[i].a, 1.0f) : 0.0f;  // NaN: 0
        out[3] = static_cast<unsigned char>(a * 255.0f + 0.5f);
    }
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
        throw InputError(name, 0, std::string("corrupt image header: ") + stbi_failure_reason());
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
        parallel_for(
            0, n,
            [&](std::size_t i) {
                const stbi_us* p = px.get() + 4 * i;
                img.data()[i] = glm::vec4(static_cast<float>(color::srgb_to_linear(p[0] / 65535.0)),
                                          static_cast<float>(color::srgb_to_linear(p[1] / 65535.0)),
                                          static_cast<float>(color::srgb_to_linear(p[2] / 65535.0)),
                                          p[3] / 65535.0f);
            },
            4096);
    } else {
        std::unique_ptr<stbi_uc, void (*)(void*)> px(
            stbi_load_from_memory(data, len, &got_w, &got_h, &got_c, 4), stbi_image_free);
        if (!px) throw InputError(name, 0, std::string("corrupt image: ") + stbi_failure_reason());
        const auto& t = decode_table();
        parallel_for(
            0, n,
            [&](std::size_t i) {
                const stbi_uc* p = px.get() + 4 * i;
                img.data()[i] = glm::vec4(t[p[0]], t[p[1]], t[p[2]], p[3] / 255.0f);
            },
            4096);
    }
    return img;
}

Image read_image(const std::filesystem::path& path) {
    return decode_image(read_file(path, std::uintmax_t{1} << 30), path.string());
}

namespace {

void put_u32(std::string& s, std::uint32_t v) {
    for (int i = 3; i >= 0; --i) s += static_cast<char>((v >> (8 * i)) & 0xFF);
}

void put_chunk(std::string& png, const char* type, const unsigned char* data, std::size_t n) {
    put_u32(png, static_cast<std::uint32_t>(n));
    std::size_t at = png.size();
    png.append(type, 4);
    png.append(reinterpret_cast<const char*>(data), n);
    uLong crc =
        crc32(0L, reinterpret_cast<const Bytef*>(png.data() + at), static_cast<uInt>(n + 4));
    put_u32(png, static_cast<std::uint32_t>(crc));
}

int paeth(int a, int b, int c) {
    int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
    return pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
}

// PNG row filtering (ISO 15948 §9): each row gets the filter whose output has the smallest sum
// of absolute values as signed bytes, the heuristic the PNG specification recommends. The five
// costs are summed in one pass; only the chosen filter is written.
inline unsigned char predict(int f, int a, int b, int c) {
    switch (f) {
        case 1:
            return static_cast<unsigned char>(a);
        case 2:
            return static_cast<unsigned char>(b);
        case 3:
            return static_cast<unsigned char>((a + b) >> 1);
        case 4:
            return static_cast<unsigned char>(paeth(a, b, c));
        default:
            return 0;
    }
}
inline int cost_of(unsigned char v) { return v < 128 ? v : 256 - v; }

void filter_row(const unsigned char* row, const unsigned char* prev, std::size_t n, int bpp,
                unsigned char* out) {
    const auto ub = static_cast<std::size_t>(bpp);
    long cost[5] = {0, 0, 0, 0, 0};
    // The costs are estimated on every third byte: the choice is nearly always the same and
    // the estimate costs a third.
    for (std::size_t i = 0; i < n; i += 3) {
        int x = row[i];
        int a = i >= ub ? row[i - ub] : 0;
        int b = prev ? prev[i] : 0;
        int c = prev && i >= ub ? prev[i - ub] : 0;
        cost[0] += cost_of(static_cast<unsigned char>(x));
        cost[1] += cost_of(static_cast<unsigned char>(x - a));
        cost[2] += cost_of(static_cast<unsigned char>(x - b));
        cost[3] += cost_of(static_cast<unsigned char>(x - ((a + b) >> 1)));
        cost[4] += cost_of(static_cast<unsigned char>(x - paeth(a, b, c)));
    }
    int f = static_cast<int>(std::min_element(cost, cost + 5) - cost);
    out[0] = static_cast<unsigned char>(f);
    unsigned char* o = out + 1;
    switch (f) {
        case 0:
            std::copy_n(row, n, o);
            break;
        case 1:
            std::copy_n(row, std::min(ub, n), o);
            for (std::size_t i = ub; i < n; ++i)
                o[i] = static_cast<unsigned char>(row[i] - row[i - ub]);
            break;
        case 2:
            for (std::size_t i = 0; i < n; ++i)
                o[i] = static_cast<unsigned char>(row[i] - (prev ? prev[i] : 0));
            break;
        default:
            for (std::size_t i = 0; i < n; ++i) {
                int a = i >= ub ? row[i - ub] : 0;
                int b = prev ? prev[i] : 0;
                int c = prev && i >= ub ? prev[i - ub] : 0;
                o[i] = static_cast<unsigned char>(row[i] - predict(f, a, b, c));
            }
    }
}

}  // namespace

namespace {

// The filtered, deflated rows of `px` (h rows of `stride` bytes, `bpp` bytes a pixel) in PNG
// chunks: IHDR with `bits` and `color_type`, sRGB when the samples are sRGB-encoded.
std::string assemble_png(const std::vector<unsigned char>& px, std::size_t w, std::size_t h,
                         int bpp, int bits, int color_type, bool srgb_chunk) {
    const std::size_t stride = px.size() / h;
    std::vector<unsigned char> filtered(h * (stride + 1));
    parallel_for(
        0, h,
        [&](std::size_t y) {
            filter_row(px.data() + y * stride, y > 0 ? px.data() + (y - 1) * stride : nullptr,
                       stride, bpp, filtered.data() + y * (stride + 1));
        },
        8);

    // Deflated in bands of kBandRows rows, each by its own worker as raw deflate ending on a
    // sync flush (byte-aligned, not final), so the bands concatenate into one zlib stream; with
    // Z_RLE a match never reaches back past its run, so cutting the stream costs only a block
    // header a band. The bands are fixed by the picture, so the bytes do not depend on the
    // threads. The zlib header and the Adler-32 of the whole (combined from the bands') are added
    // here.
    constexpr std::size_t kBandRows = 64;
    const std::size_t bands = (h + kBandRows - 1) / kBandRows,
                      band_bytes = kBandRows * (stride + 1);
    auto band_size = [&](std::size_t b) {
        return std::min(band_bytes, filtered.size() - b * band_bytes);
    };
    std::vector<std::vector<unsigned char>> z(bands);
    std::vector<uLong> sums(bands);
    std::atomic<bool> failed{false};
    parallel_for(0, bands, [&](std::size_t b) {
        const unsigned char* in = filtered.data() + b * band_bytes;
        const std::size_t n = band_size(b);
        const bool last = b + 1 == bands;
        sums[b] = adler32(adler32(0L, nullptr, 0), in, static_cast<uInt>(n));
        z_stream zs{};
        if (deflateInit2(&zs, 6, Z_DEFLATED, -15, 8, Z_RLE) != Z_OK) {
            failed = true;
            return;
        }
        z[b].resize(deflateBound(&zs, static_cast<uLong>(n)) + 16);
        zs.next_in = const_cast<unsigned char*>(in);
        zs.avail_in = static_cast<uInt>(n);
        zs.next_out = z[b].data();
        zs.avail_out = static_cast<uInt>(z[b].size());
        const int rc = deflate(&zs, last ? Z_FINISH : Z_SYNC_FLUSH);
        if ((last ? rc != Z_STREAM_END : rc != Z_OK) || zs.avail_in != 0) failed = true;
        z[b].resize(zs.total_out);
        deflateEnd(&zs);
    });
    if (failed) throw IoError("PNG encoding: zlib deflate failed");
    std::vector<unsigned char> idat = {0x78, 0x01};  // deflate, 32K window (as zlib for Z_RLE)
    uLong sum = adler32(0L, nullptr, 0);
    for (std::size_t b = 0; b < bands; ++b) {
        idat.insert(idat.end(), z[b].begin(), z[b].end());
        sum = adler32_combine(sum, sums[b], static_cast<z_off_t>(band_size(b)));
    }
    for (int i = 3; i >= 0; --i)
        idat.push_back(static_cast<unsigned char>((sum >> (8 * i)) & 0xFF));

    std::string png = "\x89PNG\r\n\x1a\n";
    unsigned char ihdr[13];
    for (int i = 0; i < 4; ++i) {
        ihdr[i] = static_cast<unsigned char>((w >> (24 - 8 * i)) & 0xFF);
        ihdr[4 + i] = static_cast<unsigned char>((h >> (24 - 8 * i)) & 0xFF);
    }
    ihdr[8] = static_cast<unsigned char>(bits);        // bits per channel
    ihdr[9] = static_cast<unsigned char>(color_type);  // 0 grey, 2 RGB, 4 grey+alpha, 6 RGBA
    ihdr[10] = ihdr[11] = ihdr[12] = 0;                // deflate, adaptive filtering, no interlace
    put_chunk(png, "IHDR", ihdr, 13);
    if (srgb_chunk) {
        // sRGB chunk: the pixels are sRGB-encoded (rendering intent: perceptual).
        const unsigned char srgb = 0;
        put_chunk(png, "sRGB", &srgb, 1);
    }
    put_chunk(png, "IDAT", idat.data(), idat.size());
    put_chunk(png, "IEND", nullptr, 0);
    return png;
}

float clamp01(float v) { return std::clamp(std::isnan(v) ? 0.0f : v, 0.0f, 1.0f); }

}  // namespace

std::string encode_png(const Image& img) {
    if (img.empty()) throw InputError("cannot write an empty image");
    const std::size_t n = img.pixel_count();
    const auto w = static_cast<std::size_t>(img.width());
    const auto h = static_cast<std::size_t>(img.height());
    auto alpha8 = [](float a) {
        return static_cast<unsigned char>(std::lround(clamp01(a) * 255.0f));
    };
    // RGB when every pixel is opaque (a quarter smaller), RGBA otherwise.
    bool opaque = true;
    // (alpha8(a) == 255 exactly when the product it rounds is at least 254.5: no lround here.)
    for (std::size_t i = 0; i < n && opaque; ++i)
        opaque = clamp01(img.data()[i].a) * 255.0f >= 254.5f;
    const int bpp = opaque ? 3 : 4;
    const auto ub = static_cast<std::size_t>(bpp);
    std::vector<unsigned char> px(ub * n);
    const auto& cells = encode_cells();
    const auto& thr = encode_thresholds();
    parallel_for(
        0, h,
        [&](std::size_t y) {
            for (std::size_t i = y * w; i < (y + 1) * w; ++i) {
                const glm::vec4& p = img.data()[i];
                unsigned char* o = px.data() + ub * i;
                o[0] = encode_srgb8(p.r, cells, thr);
                o[1] = encode_srgb8(p.g, cells, thr);
                o[2] = encode_srgb8(p.b, cells, thr);
                if (!opaque) o[3] = alpha8(p.a);
            }
        },
        8);
    return assemble_png(px, w, h, bpp, 8, opaque ? 2 : 6, true);
}

std::string encode_png16(const Image& img, int channels, bool srgb) {
    if (img.empty()) throw InputError("cannot write an empty image");
    if (channels != 1 && channels != 2 && channels != 3 && channels != 4)
        throw InputError("a PNG has 1, 2, 3 or 4 channels");
    const std::size_t n = img.pixel_count();
    const auto w = static_cast<std::size_t>(img.width());
    const auto h = static_cast<std::size_t>(img.height());
    const auto nc = static_cast<std::size_t>(channels);
    std::vector<unsigned char> px(2 * nc * n);
    auto put16 = [](unsigned char* o, float v) {  // big-endian, as PNG stores 16-bit samples
        const auto q = static_cast<unsigned>(std::lround(clamp01(v) * 65535.0f));
        o[0] = static_cast<unsigned char>(q >> 8);
        o[1] = static_cast<unsigned char>(q & 0xFF);
    };
    auto code = [srgb](float v) {
        return srgb ? static_cast<float>(color::linear_to_srgb(static_cast<double>(clamp01(v))))
                    : v;
    };
    parallel_for(
        0, h,
        [&](std::size_t y) {
            for (std::size_t i = y * w; i < (y + 1) * w; ++i) {
                const glm::vec4& p = img.data()[i];
                unsigned char* o = px.data() + 2 * nc * i;
                if (channels <= 2) {
                    put16(o, code(p.r));
                    if (channels == 2) put16(o + 2, p.a);
                } else {
                    put16(o, code(p.r));
                    put16(o + 2, code(p.g));
                    put16(o + 4, code(p.b));
                    if (channels == 4) put16(o + 6, p.a);
                }
            }
        },
        8);
    const int type = channels == 1 ? 0 : channels == 2 ? 4 : channels == 3 ? 2 : 6;
    return assemble_png(px, w, h, 2 * channels, 16, type, srgb);
}

void write_png(const std::filesystem::path& path, const Image& img, int bits) {
    if (bits != 8 && bits != 16) throw InputError("a PNG is written with 8 or 16 bits");
    write_file_atomic(path, bits == 8 ? encode_png(img) : encode_png16(img, 4, true));
}

}  // namespace depict::image
