// Line-drawing simplification (simplify/simplify.h) on arbitrary .scap text: the first byte
// picks ε (1 to 63 by twos, or with its top bit the automatic ε of simplify/scale.h), the
// strategy and whether lines may cross themselves (the default crossing angle, or 90°: every
// return a fold), the rest is the drawing. Every input ends in a result or a
// depict::Error — never a crash or a hang (libFuzzer's -timeout catches those).
#include <cstddef>
#include <cstdint>
#include <string>

#include "depict/core/error.h"
#include "depict/drawing/scap.h"
#include "depict/simplify/scale.h"
#include "depict/simplify/simplify.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size < 1) return 0;
    try {
        auto d = depict::drawing::parse_scap(
            std::string(reinterpret_cast<const char*>(data) + 1, size - 1), "fuzz.scap");
        depict::simplify::SimplifyOptions o;
        o.eps = (data[0] & 128) ? depict::simplify::auto_scale(d).epsilon
                                : 1.0f + 2.0f * static_cast<float>(data[0] % 32);
        o.strategy = (data[0] & 64) ? depict::simplify::Strategy::Longest
                                    : depict::simplify::Strategy::Average;
        if (data[0] & 32) o.crossing_angle = 90.0f;
        if (size % 3 == 0) o.cover_angle = 90.0f;  // every copy within ε joins, any direction
        auto r = depict::simplify::simplify(d, o);
        if (!r.drawing.strokes.empty()) depict::simplify::oversketch(d, r.drawing, o);
    } catch (const depict::Error&) {
    }
    return 0;
}
