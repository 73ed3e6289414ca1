// .scap sketches (drawing/scap.h) on arbitrary text, then SVG output and a small raster.
#include <cstddef>
#include <cstdint>
#include <string>

#include "depict/core/error.h"
#include "depict/drawing/raster.h"
#include "depict/drawing/scap.h"
#include "depict/drawing/svg.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    try {
        auto d = depict::drawing::parse_scap(std::string(reinterpret_cast<const char*>(data), size),
                                             "fuzz.scap");
        depict::drawing::write_svg(d);
        depict::drawing::RasterOptions o;
        o.width = 32;
        o.height = 32;
        depict::drawing::rasterize(d, o);
    } catch (const depict::Error&) {
    }
    return 0;
}
