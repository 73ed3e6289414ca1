#pragma once
//! \file The studio's 2D canvas without its window: a drawing, simplified live at a scale ε
//! (thesis ch. 7) by the same library call as `depict simplify`, over-sketched stroke by stroke
//! as `depict oversketch` merges (ch. 7.4), with undo and redo. Every action is a script
//! command (script.h) and a panel widget, so a test replays a session and compares its saved
//! files with the batch verbs'.

#include <atomic>
#include <chrono>
#include <filesystem>
#include <functional>
#include <future>
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "depict/drawing/drawing.h"
#include "depict/simplify/simplify.h"

namespace depict::studio {

class Canvas {
  public:
    //! \brief A drawing read from .svg, .scap or a Hershey .jhf font (its glyphs laid out).
    //! \throw InputError naming the file.
    static drawing::Drawing read(const std::string& path);
    Canvas(drawing::Drawing d, std::string name);

    // [SECTION] Parameters: false (and error()) for a bad value, nothing changed
    bool set_epsilon(float eps);
    //! ε chosen from the drawing (simplify::auto_scale, as `depict simplify --epsilon auto`).
    bool set_epsilon_auto();
    bool set_option(const std::string& name, const std::string& value);
    //! \brief A level-of-detail series (increasing scales), or empty: one level at ε.
    bool set_lod(const std::vector<float>& scales);
    bool set_level(int level);
    float epsilon() const { return eps_; }
    const simplify::SimplifyOptions& options() const { return options_; }
    float sketch_weight() const { return sketch_weight_; }
    const std::vector<float>& lod() const { return lod_; }
    int level() const { return level_; }

    // [SECTION] Editing
    //! \brief Over-sketch: merge a stroke drawn through `points` (canvas units, a black SVG
    //! path of `width`) into the drawing at ε, as `depict oversketch` does.
    bool stroke(const std::vector<glm::vec2>& points, float width = 2.0f);
    //! \brief Replace the drawing (a new file, lines sent from the 3D view); undoable.
    void replace(drawing::Drawing d, std::string name);
    bool undo();
    bool redo();
    bool can_undo() const { return !undo_.empty(); }
    bool can_redo() const { return !redo_.empty(); }

    // [SECTION] Results
    const drawing::Drawing& drawing() const { return drawing_; }
    //! \brief The simplified drawing at the current level (computed now when needed: the
    //! scripts' and the saves' view).
    const simplify::SimplifyResult& result();
    //! \brief The window's view: the latest finished result, never waiting. A change starts the
    //! simplification on a worker thread; the picture keeps the previous result until it ends.
    const simplify::SimplifyResult& shown();
    //! \brief Whether a simplification is running on the worker.
    bool busy() const { return job_.valid(); }
    //! \brief Called from the worker's thread when a preview or a result is ready (the studio
    //! wakes its window with it, so it need not redraw on a timer while the worker has the
    //! cores); `nullptr` stops the calls (before the window goes).
    void on_ready(std::function<void()> wake);
    //! \brief Whether shown() is a preview: while the exact result at a larger ε is computed,
    //! the window shows the nearest finer result simplified again (simplify::coarsen), which
    //! takes a few milliseconds. `option preview auto` (the default) previews when the exact
    //! simplifications of the drawing take more than kPreviewAfterMs; `on` always, `off` never.
    bool showing_preview() const { return preview_shown_; }
    const std::string& preview() const { return preview_; }
    static constexpr double kPreviewAfterMs = 100.0;
    //! \brief Whether the shown result is the current one (nothing left to simplify).
    bool settled() const { return !stale_ && !job_.valid(); }
    //! \brief The report `depict simplify --report` writes for this level (seconds left out).
    nlohmann::json report();
    //! \brief Write the result (.svg, or .png rasterised as `depict simplify -o X.png`).
    void save(const std::string& path);
    //! \brief Write the drawing itself (after over-sketching) as SVG.
    void save_drawing(const std::string& path);
    const std::string& error() const { return error_; }
    const std::string& name() const { return name_; }
    double simplify_ms = 0;  //!< the last simplification's time
    double preview_ms = 0;   //!< the last preview's time
    //! From the last change to its exact result on screen (shown(): what a user waits for);
    //! and to its preview, when one was shown.
    double latency_ms = 0, preview_latency_ms = 0;
    double stroke_ms = 0;      //!< the last over-sketched stroke's merge time
    int revision = 0;          //!< each change counts one
    int shown_revision = 0;    //!< each new result shown (exact, kept or preview) counts one
    int drawing_revision = 0;  //!< each change of the drawing itself counts one

  private:
    bool fail(const std::string& why);
    //! What changed: ε alone (the results kept for other scales still hold), the options, or
    //! the drawing itself (its picture is drawn again).
    enum class Change { Epsilon, Options, Drawing };
    //! Something changed: the result is stale.
    void changed(Change what);

    drawing::Drawing drawing_;
    std::string name_, error_;
    float eps_ = 8.0f, sketch_weight_ = 2.0f;
    simplify::SimplifyOptions options_;
    std::vector<float> lod_;
    int level_ = 0;
    std::vector<drawing::Drawing> undo_, redo_;
    struct Outcome {
        std::vector<simplify::SimplifyResult> results;
        std::string error;
        double ms = 0;
        float eps = 0.0f;    //!< the scale of a single-level result (0 for a series)
        int generation = 0;  //!< the drawing and options it was computed for
    };
    //! A preview handed from the worker to the window while the exact result is computed.
    struct Preview {
        std::mutex m;
        std::optional<Outcome> ready;
    };
    //! The worker's call to the window (on_ready), shared with the jobs.
    struct Wake {
        std::mutex m;
        std::function<void()> call;
        void operator()() {
            const std::lock_guard<std::mutex> lock(m);
            if (call) call();
        }
    };
    //! Simplify a copy of the drawing at the current options (on any thread); with `preview`,
    //! first the preview from `from` (a finer exact result), handed over through it.
    std::function<Outcome()> job(std::shared_ptr<Preview> preview = {},
                                 const simplify::SimplifyResult* from = nullptr) const;
    void take(Outcome o);
    //! The exact result at the current ε kept from earlier, if any (single level only).
    bool from_cache();
    const simplify::SimplifyResult& at_level() const;

    std::vector<simplify::SimplifyResult> results_;
    bool stale_ = true;
    std::future<Outcome> job_;
    std::shared_ptr<Preview> preview_job_;
    std::shared_ptr<Wake> wake_ = std::make_shared<Wake>();
    //! Set by the running job as it returns (before it wakes the window, so the window that
    //! wakes finds the result and need not poll for it).
    std::shared_ptr<std::atomic<bool>> finished_;
    std::string preview_ = "auto";
    bool preview_shown_ = false;
    //! The fastest exact simplification of the drawing and options (auto previews past
    //! kPreviewAfterMs), and their generation.
    double exact_ms_ = 0;
    int exact_generation_ = -1;
    //! Exact single-level results by ε for the current drawing and options (generation_),
    //! so moving the slider back is instant and a larger ε has a finer result to preview from.
    std::map<float, Outcome> cache_;
    int generation_ = 0;
    std::chrono::steady_clock::time_point changed_at_ = std::chrono::steady_clock::now();
};

//! \brief The SVG a canvas stroke is: one black path through `points`, `width` wide, on a
//! `w`×`h` canvas (what a test writes to give `depict oversketch` the same stroke).
std::string stroke_svg(const std::vector<glm::vec2>& points, float width, float w, float h);

}  // namespace depict::studio
