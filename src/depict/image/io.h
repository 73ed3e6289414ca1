#pragma once
//! \file Image files: PNG and JPEG in (8 or 16 bits, grey, grey+alpha, RGB, RGBA, through
//! stb_image), PNG out (8- or 16-bit sRGB RGBA, 16-bit data). Pixels are converted between sRGB and
//! linear light.

#include <filesystem>
#include <string>
#include <string_view>

#include "depict/image/image.h"

namespace depict::image {

//! \brief Largest image accepted, in pixels (a guard against decompression bombs).
constexpr long long kMaxPixels = 1LL << 26;
//! \brief Largest width or height accepted.
constexpr int kMaxDimension = 32768;

//! \brief Read a PNG or JPEG file. \throw InputError for a missing, corrupt, truncated,
//! unsupported or oversized file, naming it.
Image read_image(const std::filesystem::path& path);
//! \brief Decode PNG or JPEG bytes; `name` is used in error messages.
Image decode_image(std::string_view bytes, const std::string& name);

//! \brief Encode as an 8-bit sRGB RGBA PNG (deterministic bytes for the same image).
std::string encode_png(const Image& img);
//! \brief Encode with 16 bits a channel: `channels` 1 (grey: red), 2 (grey + alpha), 3 (RGB) or
//! 4 (RGBA, straight alpha); `srgb`: the colour channels sRGB-encoded and the file says so
//! (an sRGB chunk), else the values as they are, clamped to [0, 1] (data such as depth).
std::string encode_png16(const Image& img, int channels = 4, bool srgb = true);
//! \brief Write a PNG (8-bit sRGB, or 16-bit sRGB RGBA with `bits` 16) atomically
//! (core/file.h). \throw InputError / IoError.
void write_png(const std::filesystem::path& path, const Image& img, int bits = 8);

//! \brief Linear [0, 1] → 8-bit sRGB code, correctly rounded.
unsigned char linear_to_srgb8(float v);
//! \brief Every pixel as 8-bit sRGB RGBA bytes into `out` (4 a pixel, alpha linear), the
//! codes of linear_to_srgb8 with its tables looked up once (a video's frames).
void to_srgb8_rgba(const Image& img, unsigned char* out);
//! \brief 8-bit sRGB code → linear light.
float srgb8_to_linear(unsigned char v);

}  // namespace depict::image
