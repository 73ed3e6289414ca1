#include "canvas.h"

#include <fmt/format.h>

#include <chrono>
#include <cmath>

#include "depict/core/error.h"
#include "depict/core/file.h"
#include "depict/drawing/hershey.h"
#include "depict/drawing/raster.h"
#include "depict/drawing/scap.h"
#include "depict/drawing/svg.h"
#include "depict/image/io.h"
#include "depict/simplify/scale.h"

namespace depict::studio {
namespace fs = std::filesystem;
namespace {
double ms_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

std::string stroke_svg(const std::vector<glm::vec2>& points, float width, float w, float h) {
    std::string d;
    for (std::size_t i = 0; i < points.size(); ++i)
        d += fmt::format("{}{} {}", i == 0 ? "M " : " L ", points[i].x, points[i].y);
    return fmt::format(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{}\" height=\"{}\" viewBox=\"0 0 {} "
        "{}\">\n<path d=\"{}\" fill=\"none\" stroke=\"#000000\" stroke-width=\"{}\"/>\n</svg>\n",
        w, h, w, h, d, width);
}

drawing::Drawing Canvas::read(const std::string& path) {
    const std::string ext = fs::path(path).extension().string();
    if (ext == ".svg") return drawing::read_svg(path);
    if (ext == ".scap") return drawing::read_scap(path);
    if (ext == ".jhf") {
        // A font: its printable glyphs, laid out in lines of 16.
        std::string text;
        for (int c = 33; c < 127; ++c) {
            text += static_cast<char>(c);
            if ((c - 32) % 16 == 0) text += '\n';
        }
        return drawing::layout_text(drawing::read_jhf(path), text, 32.0f);
    }
    throw InputError(path, 0, "unsupported drawing format '" + ext + "' (reads .svg, .scap, .jhf)");
}

Canvas::Canvas(drawing::Drawing d, std::string name)
    : drawing_(std::move(d)), name_(std::move(name)) {
    options_.eps = eps_;
}

bool Canvas::fail(const std::string& why) {
    error_ = why;
    ++revision;
    return false;
}

void Canvas::changed(Change what) {
    changed_at_ = std::chrono::steady_clock::now();
    preview_latency_ms = 0;  // this change's, when it has one
    error_.clear();
    stale_ = true;
    ++revision;
    if (what != Change::Epsilon) {
        cache_.clear();
        ++generation_;
    }
    if (what == Change::Drawing) ++drawing_revision;
}

bool Canvas::set_epsilon(float eps) {
    if (!(eps > 0.0f) || !std::isfinite(eps))
        return fail(fmt::format("epsilon must be > 0, got {}", eps));
    const drawing::Bounds2 b = drawing_.bounds();
    const float diagonal = std::hypot(b.max.x - b.min.x, b.max.y - b.min.y);
    if (!drawing_.strokes.empty() && eps > std::max(diagonal, 1.0f))
        return fail(
            fmt::format("epsilon {} is larger than the drawing ({:.1f} across)", eps, diagonal));
    eps_ = eps;
    options_.eps = eps;
    changed(Change::Epsilon);
    return true;
}

bool Canvas::set_epsilon_auto() {
    try {
        return set_epsilon(simplify::auto_scale(drawing_).epsilon);
    } catch (const InputError& e) {
        return fail(std::string("epsilon auto: ") + e.what());
    }
}

bool Canvas::set_option(const std::string& name, const std::string& value) {
    simplify::SimplifyOptions o = options_;
    float w = sketch_weight_;
    try {
        if (name == "strategy")
            o.strategy = simplify::parse_strategy(value);
        else if (name == "attribute")
            o.attribute = simplify::parse_attribute(value);
        else if (name == "category-by")
            o.category_by = simplify::parse_category_by(value);
        else if (name == "significance")
            o.significance = simplify::parse_significance(value);
        else if (name == "preview") {
            if (value != "auto" && value != "on" && value != "off")
                throw InputError("expected auto, on or off");
            // How results are shown, not what they are: nothing to recompute.
            preview_ = value;
            ++revision;
            return true;
        } else {
            std::size_t used = 0;
            const float x = std::stof(value, &used);
            if (used != value.size() || !std::isfinite(x))
                throw InputError("'" + value + "' is not a number");
            if (name == "junction-turn") {
                if (!(x >= 0 && x <= 180)) throw InputError("must be in [0, 180]");
                o.junction_turn = x;
            } else if (name == "overlap-turn") {
                if (!(x >= 0 && x <= 180)) throw InputError("must be in [0, 180]");
                o.overlap_turn = x;
            } else if (name == "corner-angle") {
                if (!(x > 0 && x <= 180)) throw InputError("must be in (0, 180]");
                o.corner_angle = x;
            } else if (name == "crossing-angle") {
                if (!(x >= 0 && x <= 90)) throw InputError("must be in [0, 90]");
                o.crossing_angle = x;
            } else if (name == "cover-angle") {
                if (!(x >= 0 && x <= 90)) throw InputError("must be in [0, 90]");
                o.cover_angle = x;
            } else if (name == "color-range") {
                if (!(x > 0)) throw InputError("must be > 0");
                o.color_range = x;
            } else if (name == "smooth") {
                if (!(x >= 0 && x <= 100) || x != std::floor(x))
                    throw InputError("must be an integer in [0, 100]");
                o.smooth = static_cast<int>(x);
            } else if (name == "sketch-weight") {
                if (!(x > 0 && x <= 1000)) throw InputError("must be in (0, 1000]");
                w = x;
            } else {
                throw InputError(
                    "unknown option (strategy, attribute, category-by, significance, "
                    "junction-turn, overlap-turn, corner-angle, crossing-angle, cover-angle, "
                    "color-range, smooth, sketch-weight, preview)");
            }
        }
    } catch (const InputError& e) {
        return fail(name + ": " + e.what());
    } catch (const std::exception&) {
        return fail(name + ": '" + value + "' is not a number");
    }
    options_ = o;
    sketch_weight_ = w;
    changed(Change::Options);
    return true;
}

bool Canvas::set_lod(const std::vector<float>& scales) {
    for (std::size_t i = 0; i < scales.size(); ++i)
        if (!(scales[i] > 0.0f) || (i > 0 && !(scales[i] > scales[i - 1])))
            return fail("lod: the scales must be positive and increase");
    lod_ = scales;
    level_ = lod_.empty() ? 0 : std::min<int>(level_, static_cast<int>(lod_.size()) - 1);
    changed(Change::Options);
    return true;
}

bool Canvas::set_level(int level) {
    const int n = lod_.empty() ? 1 : static_cast<int>(lod_.size());
    if (level < 0 || level >= n)
        return fail(fmt::format("level {}: there are {} level(s)", level, n));
    level_ = level;
    ++revision;
    return true;
}

bool Canvas::stroke(const std::vector<glm::vec2>& points, float width) {
    if (points.size() < 2) return fail("a stroke needs at least two points");
    for (const auto& p : points)
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || std::abs(p.x) > 1e7f ||
            std::abs(p.y) > 1e7f)
            return fail("a stroke's points must be finite canvas coordinates");
    try {
        // The stroke as the SVG a user would give `depict oversketch`, read by the same reader.
        const drawing::Drawing sketch = drawing::parse_svg(
            stroke_svg(points, width, drawing_.width, drawing_.height), "stroke");
        simplify::SimplifyOptions o = options_;
        o.eps = eps_;
        const auto t0 = std::chrono::steady_clock::now();
        drawing::Drawing merged = simplify::oversketch(drawing_, sketch, o, sketch_weight_).drawing;
        stroke_ms = ms_since(t0);
        undo_.push_back(std::move(drawing_));
        redo_.clear();
        drawing_ = std::move(merged);
    } catch (const InputError& e) {
        return fail(std::string("stroke: ") + e.what());
    }
    changed(Change::Drawing);
    return true;
}

void Canvas::replace(drawing::Drawing d, std::string name) {
    undo_.push_back(std::move(drawing_));
    redo_.clear();
    drawing_ = std::move(d);
    name_ = std::move(name);
    changed(Change::Drawing);
}

bool Canvas::undo() {
    if (undo_.empty()) return fail("nothing to undo");
    redo_.push_back(std::move(drawing_));
    drawing_ = std::move(undo_.back());
    undo_.pop_back();
    changed(Change::Drawing);
    return true;
}

bool Canvas::redo() {
    if (redo_.empty()) return fail("nothing to redo");
    undo_.push_back(std::move(drawing_));
    drawing_ = std::move(redo_.back());
    redo_.pop_back();
    changed(Change::Drawing);
    return true;
}

std::function<Canvas::Outcome()> Canvas::job(std::shared_ptr<Preview> preview,
                                             const simplify::SimplifyResult* from) const {
    // Copies: the worker never touches the canvas.
    std::optional<simplify::SimplifyResult> base;
    if (preview && from) base = *from;
    return [d = drawing_, levels = lod_.empty() ? std::vector<float>{eps_} : lod_, o = options_,
            single = lod_.empty(), generation = generation_, preview, base, wake = wake_]() {
        Outcome out;
        out.eps = single ? levels[0] : 0.0f, out.generation = generation;
        if (d.strokes.empty()) return out;
        if (base) {  // only with a preview slot
            Outcome p = out;
            const auto t0 = std::chrono::steady_clock::now();
            try {
                p.results.push_back(simplify::coarsen(d, *base, o));
                p.ms = ms_since(t0);
                {
                    const std::lock_guard<std::mutex> lock(preview->m);
                    preview->ready = std::move(p);
                }
                (*wake)();
            } catch (const InputError&) {
                // No preview; the exact result follows (and reports any error).
            }
        }
        const auto t0 = std::chrono::steady_clock::now();
        try {
            // The levels as depict simplify computes them: each from the previous.
            out.results = simplify::simplify_levels(d, levels, o);
        } catch (const InputError& e) {
            out.error = e.what();
        }
        out.ms = ms_since(t0);
        return out;
    };
}

void Canvas::take(Outcome o) {
    if (o.error.empty() && o.eps > 0.0f && o.generation == generation_) {
        cache_[o.eps] = o;
        // Kept: the 32 scales nearest the current one.
        while (cache_.size() > 32) {
            auto lo = cache_.begin(), hi = std::prev(cache_.end());
            cache_.erase(std::abs(lo->first - eps_) > std::abs(hi->first - eps_) ? lo : hi);
        }
    }
    results_ = std::move(o.results);
    simplify_ms = o.ms;
    // The fastest exact result for this drawing and options (a process's first is slower).
    if (o.error.empty() && !results_.empty()) {
        exact_ms_ = o.generation == exact_generation_ ? std::min(exact_ms_, o.ms) : o.ms;
        exact_generation_ = o.generation;
    }
    preview_shown_ = false;
    ++shown_revision;
    if (!o.error.empty()) error_ = o.error;
}

bool Canvas::from_cache() {
    if (!lod_.empty()) return false;
    const auto it = cache_.find(eps_);
    if (it == cache_.end()) return false;
    results_ = it->second.results;
    simplify_ms = it->second.ms;
    preview_shown_ = false;
    ++shown_revision;
    return true;
}

void Canvas::on_ready(std::function<void()> wake) {
    const std::lock_guard<std::mutex> lock(wake_->m);
    wake_->call = std::move(wake);
}

const simplify::SimplifyResult& Canvas::at_level() const {
    static const simplify::SimplifyResult none;
    if (results_.empty()) return none;
    return results_[static_cast<std::size_t>(
        std::min<int>(level_, static_cast<int>(results_.size()) - 1))];
}

const simplify::SimplifyResult& Canvas::result() {
    if (job_.valid()) take(job_.get());  // a running job: its result is for an older state
    if (preview_job_) {
        const std::lock_guard<std::mutex> lock(preview_job_->m);
        if (preview_job_->ready) preview_ms = preview_job_->ready->ms;
    }
    preview_job_.reset();
    if (stale_) {
        stale_ = false;
        if (!from_cache()) take(job()());
    }
    return at_level();
}

const simplify::SimplifyResult& Canvas::shown() {
    auto since_change = [&] { return ms_since(changed_at_); };
    if (job_.valid() &&
        (*finished_ || job_.wait_for(std::chrono::seconds(0)) == std::future_status::ready)) {
        take(job_.get());  // a finished job: returns at once
        preview_job_.reset();
        if (!stale_) latency_ms = since_change();
    }
    if (job_.valid() && preview_job_) {
        std::optional<Outcome> p;
        {
            const std::lock_guard<std::mutex> lock(preview_job_->m);
            p.swap(preview_job_->ready);
        }
        if (p) {
            results_ = std::move(p->results);
            preview_ms = p->ms;
            preview_latency_ms = since_change();
            preview_shown_ = true;
            ++shown_revision;
        }
    }
    if (stale_ && !job_.valid()) {
        stale_ = false;
        if (from_cache()) {
            latency_ms = since_change();
            return at_level();
        }
        // A preview from the nearest finer exact result, when ε grew past one.
        const simplify::SimplifyResult* from = nullptr;
        // Auto: only where the exact result is slow to come. Below kPreviewAfterMs it is on
        // screen soon enough itself, and a preview would delay it (its coarsening and its
        // picture take the cores the exact job needs).
        const bool wanted = preview_ == "on" || (preview_ == "auto" && exact_ms_ > kPreviewAfterMs);
        if (wanted && lod_.empty()) {
            const auto it = cache_.lower_bound(eps_);
            if (it != cache_.begin() && !std::prev(it)->second.results.empty())
                from = &std::prev(it)->second.results[0];
        }
        preview_job_ = from ? std::make_shared<Preview>() : nullptr;
        // The whole machine: a re-simplification is short, and its latency is what the user
        // waits for; the window shares the cores for that long (the palette and pattern tools,
        // whose work lasts seconds, leave it a core: worker.h).
        finished_ = std::make_shared<std::atomic<bool>>(false);
        job_ = std::async(std::launch::async,
                          [work = job(preview_job_, from), finished = finished_, wake = wake_] {
                              Outcome o = work();
                              *finished = true;
                              (*wake)();
                              return o;
                          });
    }
    return at_level();
}

nlohmann::json Canvas::report() {
    const simplify::SimplifyResult& r = result();
    const drawing::Drawing& in = level_ == 0 || results_.size() < 2
                                     ? drawing_
                                     : results_[static_cast<std::size_t>(level_ - 1)].drawing;
    nlohmann::json j =
        simplify::summary_json(in, r, lod_.empty() ? eps_ : lod_[static_cast<std::size_t>(level_)]);
    j["drawing_strokes"] = drawing_.strokes.size();
    j["simplify_ms"] = simplify_ms;
    j["stroke_ms"] = stroke_ms;
    j["preview_ms"] = preview_ms;
    j["latency_ms"] = latency_ms;
    j["preview_latency_ms"] = preview_latency_ms;
    j["error"] = error_;
    return j;
}

void Canvas::save(const std::string& path) {
    const std::string ext = fs::path(path).extension().string();
    if (ext != ".svg" && ext != ".png")
        throw InputError(path, 0, "the result is saved as .svg or .png");
    const simplify::SimplifyResult& r = result();
    if (r.drawing.strokes.empty())
        throw InputError(path, 0,
                         "nothing to save: " + (error_.empty() ? "the drawing is empty" : error_));
    if (ext == ".svg")
        write_file_atomic(path, drawing::write_svg(r.drawing));
    else
        image::write_png(path, drawing::rasterize(r.drawing));
}

void Canvas::save_drawing(const std::string& path) {
    if (fs::path(path).extension() != ".svg")
        throw InputError(path, 0, "the drawing is saved as .svg");
    write_file_atomic(path, drawing::write_svg(drawing_));
}

}  // namespace depict::studio
