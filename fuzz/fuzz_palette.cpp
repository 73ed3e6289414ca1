// Palettes (palette/): the first byte picks what is fuzzed. Even: a palette JSON document
// (palette_io.h), then a recolouring of a small picture with it. Odd: a small picture made of
// the bytes (width from the second byte, RGBA samples after), its palette at options taken
// from the first byte. Every input ends in a result or a depict::Error — never a crash.
#include <cstddef>
#include <cstdint>
#include <string>

#include "depict/core/error.h"
#include "depict/palette/palette_io.h"
#include "depict/palette/recolor.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace depict;
    if (size < 2) return 0;
    try {
        if ((data[0] & 1) == 0) {
            const palette::Palette p = palette::parse_palette_json(
                std::string(reinterpret_cast<const char*>(data) + 1, size - 1), "fuzz.json");
            image::Image img(4, 3, glm::vec4(0.3f, 0.5f, 0.2f, 1.0f));
            std::vector<palette::GaussianMap> maps;
            for (const auto& q : p.prototypes) maps.push_back(palette::axes_map(q, q));
            palette::recolor(img, p, maps);
        } else {
            const int w = 1 + data[1] % 32;
            const std::size_t pixels = (size - 2) / 4;
            const int h = static_cast<int>(pixels / static_cast<std::size_t>(w));
            if (h < 1 || h > 64) return 0;
            image::Image img(w, h);
            for (int i = 0; i < w * h; ++i)
                for (int c = 0; c < 4; ++c)
                    img.pixels()[static_cast<std::size_t>(i)][c] =
                        static_cast<float>(data[2 + 4 * i + c]) / 255.0f;
            palette::PaletteOptions o;
            o.mean_shift.sigma_d = 1 + (data[0] >> 1) % 4;
            o.tolerance = 1 + (data[0] >> 3) % 16;
            o.max_colors = (data[0] & 0x80) ? 3 : 0;
            o.keep_terms_apart = (data[0] & 0x40) != 0;
            palette::extract_palette(img, o);
        }
    } catch (const depict::Error&) {
    }
    return 0;
}
