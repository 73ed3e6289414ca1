// Synthesis from real drawn strokes: Hershey glyphs (hershey-fonts-data) laid out as a pattern
// of small figures, each glyph one element; the result keeps the figures whole and the
// statistics close.
#include <gtest/gtest.h>

#include "depict/drawing/hershey.h"
#include "depict/synth/statistics.h"
#include "depict/synth/synthesis.h"
#include "helpers.h"

namespace depict::synth {
namespace {

TEST(SynthData, HersheyGlyphsAsSmallFigures) {
    DEPICT_REQUIRE_DATA(font, "deb/usr/share/hershey-fonts/futural.jhf");
    // Three rows of letters two spaces apart: 21 glyphs, 31 strokes (an x is two).
    const drawing::Drawing ref = drawing::layout_text(
        drawing::read_jhf(font), "o  x  o  x  o  x  o\nx  o  x  o  x  o  x\no  x  o  x  o  x  o",
        24.0f);
    ASSERT_EQ(ref.strokes.size(), 31u);
    // At ε = 3 the two crossing strokes of an x are separate elements (neither box is within ε
    // of the other everywhere); at ε = 6, below the letter spacing, each glyph is one figure.
    EXPECT_EQ(analyze(ref, {3.0, Fit::Skeleton, 2}).elements.size(), 31u);
    const Analysis a = analyze(ref, {6.0, Fit::Skeleton, 2});
    EXPECT_EQ(a.elements.size(), 21u);
    Target t;
    t.region = geom::Region::rectangle(0, 0, 400, 300);
    const Synthesis s = synthesize(a, t, SynthesisOptions{});
    const auto rep = compare_statistics(reference_statistics(a), result_statistics(a, s), 2);
    EXPECT_NEAR(rep["distances"]["density_ratio"].get<double>(), 1.0, 0.05);
    EXPECT_LT(rep["distances"]["ks_length"].get<double>(), 0.35);
    EXPECT_LT(rep["distances"]["ks_thickness"].get<double>(), 0.35);
    // Every result element is a whole reference glyph: its stroke count is one of theirs.
    for (std::size_t i = 0; i < s.element_strokes.size(); ++i)
        EXPECT_EQ(s.element_strokes[i].size(),
                  a.elements[static_cast<std::size_t>(s.source[i])].strokes.size());
}

}  // namespace
}  // namespace depict::synth
