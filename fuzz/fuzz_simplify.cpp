// Line-drawing simplification (simplify/simplify.h) on arbitrary .scap text: the first byte
// picks ε (1 to 64, or with its top bit the automatic ε of simplify/scale.h), the rest is the
// drawing. Every input ends in a result or a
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
                                : 1.0f + static_cast<float>(data[0] % 64);
        o.strategy = (data[0] & 64) ? depict::simplify::Strategy::Longest
                                    : depict::simplify::Strategy::Average;
        auto r = depict::simplify::simplify(d, o);
        if (!r.drawing.strokes.empty()) depict::simplify::oversketch(d, r.drawing, o);
    } catch (const depict::Error&) {
    }
    return 0;
}
