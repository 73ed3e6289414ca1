// Stroke-pattern analysis and synthesis (synth/) on arbitrary .scap text: the first byte picks
// ε, the dimension, the rings and the variation; the target is a small rectangle or path. Every
// input ends in a result or a depict::Error — never a crash or a hang.
#include <cstddef>
#include <cstdint>
#include <string>

#include "depict/core/error.h"
#include "depict/drawing/scap.h"
#include "depict/synth/statistics.h"
#include "depict/synth/synthesis.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace depict;
    if (size < 1) return 0;
    try {
        const auto d = drawing::parse_scap(
            std::string(reinterpret_cast<const char*>(data) + 1, size - 1), "fuzz.scap");
        synth::AnalysisOptions ao;
        ao.scale = 1.0 + data[0] % 16;
        ao.dimension = (data[0] & 16) ? 1 : 2;
        const auto a = synth::analyze(d, ao);
        synth::Target t;
        t.dimension = ao.dimension;
        t.region = geom::Region::rectangle(0, 0, 200, 150);
        t.path = {{0, 0}, {150, 40}, {300, 0}};
        synth::SynthesisOptions so;
        so.rings = 1 + (data[0] >> 5) % 3;
        so.variation = (data[0] & 128) ? 0.7 : 0.0;
        const auto s = synth::synthesize(a, t, so);
        synth::compare_statistics(synth::reference_statistics(a), synth::result_statistics(a, s),
                                  ao.dimension);
    } catch (const depict::Error&) {
    }
    return 0;
}
