// SVG reading in MB/s on real openclipart drawings (Debian openclipart-svg): the two in the test
// set and the package's largest. The peer is the XML parse alone (pugixml, which the reader
// uses): the ratio says what flattening, styles and transforms add to it.
#include <benchmark/benchmark.h>

#include <pugixml.hpp>
#include <string>

#include "bench_data.h"
#include "depict/core/file.h"
#include "depict/drawing/svg.h"

namespace {
using namespace depict;

const char* const kFiles[] = {
    "deb/usr/share/openclipart/svg/animals/mammals/horses/cavallo_architetto_franc_02.svg",
    "deb/usr/share/openclipart/svg/transportation/shelby_cobra_blueprint_i_01.svg",
    "deb/usr/share/openclipart/svg/people/clothing/hats/jacob_leisler_mo_01.svg",
};

const std::string* text_of(int which) {
    static std::string texts[3];
    static bool loaded[3] = {false, false, false};
    if (!loaded[which]) {
        loaded[which] = true;
        auto p = bench::data_file(kFiles[which]);
        if (!p.empty()) texts[which] = read_file(p);
    }
    return texts[which].empty() ? nullptr : &texts[which];
}

void BM_SvgRead(benchmark::State& state) {
    const std::string* text = text_of(static_cast<int>(state.range(0)));
    if (!text) {
        state.SkipWithError("openclipart-svg missing (scripts/test-data.sh)");
        return;
    }
    // The largest file is fill-only artwork: read its outlines, so it has strokes to make.
    drawing::SvgReadOptions o;
    if (state.range(0) == 2) o.fills = drawing::FillRule::Outline;
    state.SetLabel(state.range(0) == 2 ? "fills outlined" : "");
    std::size_t strokes = 0, samples = 0;
    for (auto _ : state) {
        drawing::Drawing d = drawing::parse_svg(*text, "bench.svg", o);
        strokes = d.strokes.size(), samples = d.sample_count();
        benchmark::DoNotOptimize(d.strokes.data());
    }
    state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * text->size()));
    state.counters["KB"] = static_cast<double>(text->size()) / 1024.0;
    state.counters["strokes"] = static_cast<double>(strokes);
    state.counters["samples"] = static_cast<double>(samples);
}

void BM_XmlParseOnly(benchmark::State& state) {
    const std::string* text = text_of(static_cast<int>(state.range(0)));
    if (!text) {
        state.SkipWithError("openclipart-svg missing (scripts/test-data.sh)");
        return;
    }
    for (auto _ : state) {
        pugi::xml_document doc;
        doc.load_buffer(text->data(), text->size());
        benchmark::DoNotOptimize(doc.first_child());
    }
    state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * text->size()));
    state.counters["KB"] = static_cast<double>(text->size()) / 1024.0;
}

BENCHMARK(BM_SvgRead)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_XmlParseOnly)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);

}  // namespace
