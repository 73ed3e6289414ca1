// Style documents (scene/style.h with its toon and X-Toon parts) and toon texture specs
// (render/toon/toon_texture.h) on arbitrary text.
#include <cstddef>
#include <cstdint>
#include <string>

#include "depict/core/error.h"
#include "depict/render/toon/toon_renderer.h"
#include "depict/render/toon/toon_texture.h"
#include "depict/render/toon/xtoon.h"
#include "depict/scene/style.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        auto style = depict::scene::parse_style(text, "/nonexistent/fuzz.json");
        if (style.shading == "xtoon")
            depict::render::xtoon_from_style(style);
        else
            depict::render::toon_shading_from_style(style);
    } catch (const depict::Error&) {
    }
    try {
        depict::render::build_toon_texture_file(text, "/nonexistent/fuzz.json");
    } catch (const depict::Error&) {
    }
    return 0;
}
