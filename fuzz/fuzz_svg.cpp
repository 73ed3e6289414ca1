// The SVG reader (drawing/svg.h) on arbitrary bytes, then SVG output and a small raster. Every
// input ends in a drawing or a depict::Error.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "depict/core/error.h"
#include "depict/drawing/raster.h"
#include "depict/drawing/svg.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    try {
        std::string_view text(reinterpret_cast<const char*>(data), size);
        depict::drawing::SvgReadOptions so;
        so.tolerance = 0.5;
        auto d = depict::drawing::parse_svg(text, "fuzz.svg", so);
        depict::drawing::write_svg(d, depict::drawing::WidthStyle::Outline);
        depict::drawing::RasterOptions o;
        o.width = 32;
        o.height = 32;
        depict::drawing::rasterize(d, o);
    } catch (const depict::Error&) {
    }
    return 0;
}
