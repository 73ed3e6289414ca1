// Style documents (scene/style.h and the toon section) on arbitrary text.
#include <cstddef>
#include <cstdint>
#include <string>

#include "depict/core/error.h"
#include "depict/render/toon/toon_renderer.h"
#include "depict/scene/style.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    try {
        auto style = depict::scene::parse_style(
            std::string(reinterpret_cast<const char*>(data), size), "/nonexistent/fuzz.json");
        depict::render::toon_shading_from_style(style);
    } catch (const depict::Error&) {
    }
    return 0;
}
