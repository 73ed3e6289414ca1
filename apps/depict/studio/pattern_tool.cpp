#include "pattern_tool.h"

#include <chrono>
#include <cmath>

#include "../cli.h"
#include "depict/core/error.h"
#include "depict/core/file.h"
#include "depict/drawing/svg.h"
#include "depict/synth/statistics.h"
#include "worker.h"

namespace depict::studio {

PatternTool::PatternTool(drawing::Drawing reference, std::string name) {
    s_.reference = std::move(reference);
    s_.name = std::move(name);
}

PatternTool::~PatternTool() {
    if (job_.valid()) job_.wait();
}

bool PatternTool::fail(const std::string& why) {
    error_ = why;
    return false;
}

void PatternTool::commit(State next) {
    history_.record(std::move(s_));
    s_ = std::move(next);
    error_.clear();
    stale_ = true;
}

void PatternTool::set_reference(drawing::Drawing d, std::string name) {
    State n = s_;
    n.reference = std::move(d);
    n.name = std::move(name);
    commit(std::move(n));
}

bool PatternTool::reference_stroke(const std::vector<glm::vec2>& points, float width) {
    if (points.size() < 2) return fail("a reference stroke needs two points or more");
    if (!(width > 0.0f && width < 1000.0f)) return fail("the pen width must be in (0, 1000)");
    State n = s_;
    drawing::Stroke st;
    for (const auto& p : points) {
        drawing::Sample q;
        q.position = p;
        q.width = width;
        st.samples.push_back(q);
    }
    st.id = static_cast<int>(n.reference.strokes.size());
    n.reference.strokes.push_back(std::move(st));
    for (const auto& p : points) {
        n.reference.width = std::max(n.reference.width, p.x);
        n.reference.height = std::max(n.reference.height, p.y);
    }
    commit(std::move(n));
    return true;
}

bool PatternTool::set_option(const std::string& name, const std::string& value) {
    State n = s_;
    auto number = [&](double lo, double hi) {
        std::size_t used = 0;
        double v = 0;
        try {
            v = std::stod(value, &used);
        } catch (const std::exception&) {
            used = 0;
        }
        if (used != value.size() || !std::isfinite(v) || v < lo || v > hi)
            throw InputError(name + " must be a number in [" + std::to_string(lo) + ", " +
                             std::to_string(hi) + "], got '" + value + "'");
        return v;
    };
    try {
        if (name == "scale") {
            n.scale = number(1e-6, 1e6);
        } else if (name == "variation") {
            n.variation = number(0, 1);
        } else if (name == "rings") {
            n.rings = static_cast<int>(number(1, 5));
            if (n.rings != number(1, 5)) throw InputError("rings must be 1, 2, 3, 4 or 5");
        } else if (name == "seed") {
            n.seed = static_cast<std::uint64_t>(number(0, 1e15));
        } else if (name == "fit") {
            if (value != "skeleton" && value != "outline")
                throw InputError("fit must be skeleton or outline, got '" + value + "'");
            n.fit = value;
        } else if (name == "orient") {
            if (value != "on" && value != "off") throw InputError("orient: on or off");
            n.orient = value == "on";
        } else {
            throw InputError("unknown pattern option '" + name +
                             "' (scale, fit, rings, variation, seed, orient)");
        }
    } catch (const InputError& e) {
        return fail(e.what());
    }
    commit(std::move(n));
    return true;
}

namespace {
double ring_area(const std::vector<glm::vec2>& r) {
    double a = 0;
    for (std::size_t i = 0; i < r.size(); ++i) {
        const glm::vec2 p = r[i], q = r[(i + 1) % r.size()];
        a += static_cast<double>(p.x) * q.y - static_cast<double>(q.x) * p.y;
    }
    return 0.5 * a;
}
}  // namespace

bool PatternTool::region(const std::vector<glm::vec2>& ring) {
    if (ring.size() < 3) return fail("a region needs a closed ring of three points or more");
    if (!(std::abs(ring_area(ring)) > 1e-6))
        return fail("the ring encloses no area (its points lie on a line)");
    State n = s_;
    if (n.kind != Kind::Region) n.lines.clear();
    n.kind = Kind::Region;
    n.lines.push_back(ring);
    commit(std::move(n));
    return true;
}

bool PatternTool::path(const std::vector<glm::vec2>& points) {
    if (points.size() < 2) return fail("a path needs two points or more");
    State n = s_;
    n.kind = Kind::Path;
    n.lines = {points};
    commit(std::move(n));
    return true;
}

bool PatternTool::rect(int width, int height) {
    if (width < 1 || height < 1 || width > 16384 || height > 16384)
        return fail("the rectangle must be 1 to 16384 units a side");
    State n = s_;
    n.kind = Kind::Rect;
    n.lines.clear();
    n.rect_w = width, n.rect_h = height;
    commit(std::move(n));
    return true;
}

bool PatternTool::clear_target() {
    if (s_.kind == Kind::None) return fail("no target to clear");
    State n = s_;
    n.kind = Kind::None;
    n.lines.clear();
    commit(std::move(n));
    return true;
}

bool PatternTool::step(bool back) {
    if (!(back ? history_.undo(s_) : history_.redo(s_)))
        return fail(back ? "nothing to undo" : "nothing to redo");
    error_.clear();
    stale_ = true;
    return true;
}

drawing::Drawing PatternTool::target_of(const State& s) {
    drawing::Drawing d;
    d.width = s.reference.width;
    d.height = s.reference.height;
    for (const auto& line : s.lines) {
        drawing::Stroke st;
        for (const auto& p : line) {
            drawing::Sample q;
            q.position = p;
            st.samples.push_back(q);
        }
        st.closed = s.kind == Kind::Region;
        st.id = static_cast<int>(d.strokes.size());
        d.strokes.push_back(std::move(st));
    }
    return d;
}

drawing::Drawing PatternTool::target_drawing() const { return target_of(s_); }

PatternTool::Result PatternTool::compute(const State& s) {
    Result r;
    const auto t0 = std::chrono::steady_clock::now();
    try {
        synth::AnalysisOptions ao;
        ao.scale = s.scale;
        ao.fit = s.fit == "outline" ? synth::Fit::Outline : synth::Fit::Skeleton;
        synth::Target t;
        if (s.kind == Kind::Rect)
            t = synth::rect_target(s.rect_w, s.rect_h);
        else if (s.kind == Kind::Region)
            t = synth::region_target(target_of(s), "region");
        else if (s.kind == Kind::Path)
            t = synth::path_target(target_of(s), "path");
        ao.dimension = s.kind == Kind::None ? 2 : t.dimension;
        r.analysis = synth::analyze(s.reference, ao);
        if (s.kind != Kind::None) {
            synth::SynthesisOptions so;
            so.rings = s.rings;
            so.variation = s.variation;
            so.seed = s.seed;
            so.orient = s.orient;
            const synth::Synthesis syn = synth::synthesize(*r.analysis, t, so);
            r.pattern = syn.drawing;
            r.report =
                synth::compare_statistics(synth::reference_statistics(*r.analysis),
                                          synth::result_statistics(*r.analysis, syn), t.dimension);
            r.report["parameters"] = {{"scale", s.scale},         {"rings", s.rings},
                                      {"variation", s.variation}, {"seed", s.seed},
                                      {"dimension", t.dimension}, {"fit", s.fit},
                                      {"orient", s.orient}};
            r.report["elements"] = {{"reference", r.analysis->elements.size()},
                                    {"result", syn.seeds.size()},
                                    {"unmatched", syn.unmatched}};
        }
    } catch (const Error& e) {
        r = Result{};
        r.error = e.what();
    }
    r.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    return r;
}

void PatternTool::take(Result r) {
    if (!r.error.empty()) error_ = r.error;
    r.serial = ++serial_;
    result_ = std::move(r);
}

const PatternTool::Result& PatternTool::result() {
    if (job_.valid()) take(job_.get());
    if (stale_ || !result_) {
        stale_ = false;
        take(compute(s_));
    }
    return *result_;
}

const PatternTool::Result* PatternTool::shown() {
    if (job_.valid() && job_.wait_for(std::chrono::seconds(0)) == std::future_status::ready)
        take(job_.get());
    if (stale_ && !job_.valid()) {
        stale_ = false;
        job_ = std::async(std::launch::async,
                          [s = s_] { return leave_a_core([&] { return compute(s); }); });
    }
    return result_ ? &*result_ : nullptr;
}

void PatternTool::save(const std::string& path) {
    cli::check_drawing_output(path, "the pattern");
    const Result& r = result();
    if (!r.error.empty()) throw InputError(r.error);
    if (!has_target()) throw InputError("no target yet (region, path or rect)");
    cli::write_drawing(path, r.pattern);
}

void PatternTool::save_analysis(const std::string& path) {
    cli::check_drawing_output(path, "the analysis");
    const Result& r = result();
    if (!r.analysis) throw InputError(r.error);
    cli::write_drawing(path, synth::analysis_drawing(*r.analysis));
}

void PatternTool::save_report(const std::string& path) {
    cli::check_output(path, {".json"}, "the pattern report");
    const Result& r = result();
    nlohmann::json j = r.report.is_null() ? nlohmann::json::object() : r.report;
    if (r.analysis) j["analysis"] = synth::analysis_report(*r.analysis);
    j["error"] = r.error;
    j["seconds"] = r.ms / 1000.0;
    write_file_atomic(path, j.dump(2) + "\n");
}

void PatternTool::save_reference(const std::string& path) {
    cli::check_output(path, {".svg"}, "the reference");
    write_file_atomic(path, drawing::write_svg(s_.reference));
}

}  // namespace depict::studio
