#include "palette_tool.h"

#include <fmt/format.h>

#include <chrono>
#include <filesystem>

#include "depict/core/error.h"
#include "depict/core/file.h"
#include "depict/core/progress.h"
#include "depict/image/io.h"
#include "depict/palette/palette_io.h"
#include "depict/palette/pictures.h"
#include "worker.h"

namespace depict::studio {
namespace fs = std::filesystem;

namespace {

// The options as one string: the cache's key (same options, same extraction).
std::string key_of(const cli::PaletteArgs& a) {
    return fmt::format("{}|{}|{}|{}|{}|{}|{}|{}|{}|{}|{}|{}|{}|{}", a.tolerance, a.sigma_d,
                       a.sigma_r, a.metric, a.kernel, a.speedup, a.merge_fraction, a.max_colors,
                       a.max_colors_by, a.keep_terms_apart, a.term_similarity, a.background,
                       a.background_tolerance, a.max_pixels);
}

double number(const std::string& s) {
    std::size_t used = 0;
    const double v = std::stod(s, &used);
    if (used != s.size() || !std::isfinite(v)) throw std::invalid_argument(s);
    return v;
}

}  // namespace

image::Image PaletteTool::read(const std::string& path) { return image::read_image(path); }

PaletteTool::PaletteTool(image::Image picture, std::string name)
    : picture_(std::move(picture)), name_(std::move(name)) {
    picture_shared_ = std::make_shared<const image::Image>(picture_);
}

PaletteTool::~PaletteTool() {
    if (job_.valid()) job_.wait();
}

bool PaletteTool::fail(const std::string& why) {
    error_ = why;
    return false;
}

PaletteTool::State PaletteTool::state() const { return {args_, edits_, like_name_, like_}; }

void PaletteTool::restore(const State& s) {
    args_ = s.args;
    edits_ = s.edits;
    like_name_ = s.like_name;
    like_ = s.like;
}

void PaletteTool::changed() {
    error_.clear();
    stale_ = true;
    ++revision;
}

bool PaletteTool::set_option(const std::string& name, const std::string& value) {
    cli::PaletteArgs a = args_;
    try {
        if (name == "tolerance")
            a.tolerance = number(value);
        else if (name == "sigma-d")
            a.sigma_d = number(value);
        else if (name == "sigma-r")
            a.sigma_r = number(value);
        else if (name == "merge-fraction")
            a.merge_fraction = number(value);
        else if (name == "background-tolerance")
            a.background_tolerance = number(value);
        else if (name == "max-colors")
            a.max_colors = static_cast<int>(number(value));
        else if (name == "max-pixels")
            a.max_pixels = static_cast<long long>(number(value));
        else if (name == "max-colors-by")
            a.max_colors_by = value;
        else if (name == "metric")
            a.metric = value;
        else if (name == "kernel")
            a.kernel = value;
        else if (name == "speedup")
            a.speedup = value;
        else if (name == "background")
            a.background = value;
        else if (name == "keep-terms-apart") {
            if (value != "on" && value != "off") return fail("keep-terms-apart: on or off");
            a.keep_terms_apart = value == "on";
        } else if (name == "term-similarity") {
            a.term_similarity = number(value);
        } else {
            return fail("unknown palette option '" + name +
                        "' (tolerance, sigma-d, sigma-r, metric, kernel, speedup, "
                        "merge-fraction, max-colors, max-colors-by, keep-terms-apart, "
                        "term-similarity, background, background-tolerance, max-pixels)");
        }
        palette::validate_options(a.options());  // the verb's checks and messages
    } catch (const InputError& e) {
        return fail(e.what());
    } catch (const std::exception&) {
        return fail(name + ": '" + value + "' is not a number");
    }
    history_.record(state());
    args_ = a;
    changed();
    return true;
}

bool PaletteTool::edit(const std::string& which, const std::string& name,
                       const std::string& value) {
    const std::string e = which + ":" + name + "=" + value;
    const Result& r = result();
    if (!r.extraction) return fail("edit: no palette (" + r.error + ")");
    std::vector<std::string> all = edits_;
    all.push_back(e);
    try {
        palette::plan_edits(r.extraction->palette, all, {});  // the verb's checks and messages
    } catch (const InputError& err) {
        return fail(err.what());
    }
    history_.record(state());
    edits_ = std::move(all);
    changed();
    return true;
}

bool PaletteTool::transfer(const std::string& path) {
    std::shared_ptr<const image::Image> like;
    if (!path.empty()) {
        try {
            like = std::make_shared<const image::Image>(image::read_image(path));
        } catch (const InputError& e) {
            return fail(e.what());
        }
    }
    history_.record(state());
    like_ = std::move(like);
    like_name_ = path;
    like_cache_ = std::make_shared<Cache>();
    changed();
    return true;
}

bool PaletteTool::step(bool back) {
    State s = state();
    if (!(back ? history_.undo(s) : history_.redo(s)))
        return fail(back ? "nothing to undo" : "nothing to redo");
    restore(s);
    like_cache_ = std::make_shared<Cache>();
    changed();
    return true;
}

std::function<PaletteTool::Result()> PaletteTool::job() {
    // Everything the worker needs, copied or shared: the window goes on changing the tool.
    return [picture = picture_shared_, args = args_, edits = edits_, like = like_, cache = cache_,
            like_cache = like_cache_, done = &rows_done_, total = &rows_total_]() {
        return leave_a_core([&] {
            Result r;
            const auto t0 = std::chrono::steady_clock::now();
            try {
                const palette::PaletteOptions o = args.options();
                const std::string key = key_of(args);
                if (cache->key != key || !cache->extraction) {
                    const int rows =
                        palette::analysed_size(picture->width(), picture->height(), o.max_pixels)
                            .second;
                    *done = 0;
                    *total = static_cast<std::size_t>(rows);
                    Progress::Scope scope(
                        [done](const std::string&, std::size_t d, std::size_t) { *done = d; });
                    Progress bar("mean shift", static_cast<std::size_t>(rows));
                    cache->extraction = std::make_shared<const palette::Extraction>(
                        palette::extract_palette(*picture, o, &bar));
                    cache->key = key;
                }
                r.extraction = cache->extraction;
                const palette::Palette& from = r.extraction->palette;
                const palette::RecolorOptions ro;
                if (like) {
                    if (like_cache->key != key || !like_cache->extraction) {
                        like_cache->extraction = std::make_shared<const palette::Extraction>(
                            palette::extract_palette(*like, o));
                        like_cache->key = key;
                    }
                    r.plan = palette::plan_like(from, like_cache->extraction->palette,
                                                palette::Matching::Share, ro);
                } else {
                    r.plan = palette::plan_edits(from, edits, ro);
                }
                r.recolored = palette::recolor(*picture, from, r.plan.maps, ro);
            } catch (const Error& e) {
                r = Result{};
                r.error = e.what();
            }
            r.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                       .count();
            return r;
        });
    };
}

void PaletteTool::take(Result r) {
    if (!r.error.empty()) error_ = r.error;
    r.serial = ++serial_;
    result_ = std::move(r);
}

const PaletteTool::Result& PaletteTool::result() {
    if (job_.valid()) take(job_.get());  // a running job: its result may be for an older state
    if (stale_ || !result_) {
        stale_ = false;
        take(job()());
    }
    return *result_;
}

const PaletteTool::Result* PaletteTool::shown() {
    if (job_.valid() && job_.wait_for(std::chrono::seconds(0)) == std::future_status::ready)
        take(job_.get());
    if (stale_ && !job_.valid()) {
        stale_ = false;
        job_ = std::async(std::launch::async, job());
    }
    return result_ ? &*result_ : nullptr;
}

namespace {
const PaletteTool::Result& usable(const PaletteTool::Result& r) {
    if (!r.extraction) throw InputError("no palette: " + r.error);
    return r;
}
}  // namespace

void PaletteTool::save_palette(const std::string& path) {
    const Result& r = usable(result());
    palette::write_palette(path, *r.extraction, name_);
}

void PaletteTool::save_target(const std::string& path) {
    if (fs::path(path).extension() != ".json")
        throw InputError(path, 0, "the edited palette is a .json file");
    const Result& r = usable(result());
    write_file_atomic(path, palette::palette_json(r.plan.target).dump(2) + "\n");
}

void PaletteTool::save_recolored(const std::string& path) {
    if (fs::path(path).extension() != ".png")
        throw InputError(path, 0, "the recoloured picture is a .png file");
    image::write_png(path, usable(result()).recolored);
}

void PaletteTool::save_picture(const std::string& kind, const std::string& path) {
    const std::string ext = fs::path(path).extension().string();
    const Result& r = usable(result());
    if (kind == "swatch" && ext == ".svg")
        write_file_atomic(path, palette::swatch_svg(r.extraction->palette));
    else if (ext != ".png")
        throw InputError(path, 0, kind + " is a .png file" + (kind == "swatch" ? " or .svg" : ""));
    else if (kind == "swatch")
        image::write_png(path, palette::swatch_image(r.extraction->palette));
    else if (kind == "segmentation")
        image::write_png(path, palette::segmentation_image(*r.extraction));
    else if (kind == "scatter")
        image::write_png(path, palette::scatter_image(*r.extraction));
    else
        throw InputError("unknown picture '" + kind + "' (swatch, segmentation, scatter)");
}

}  // namespace depict::studio
