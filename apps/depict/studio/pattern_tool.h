#pragma once
//! \file The studio's stroke-pattern tool without its window (thesis ch. 8): a reference
//! pattern (a drawing opened, or strokes drawn by hand), its analysed elements, and a region
//! (rings: holes allowed), a path or a rectangle filled by synthesis — the library calls of
//! `depict analyze` and `depict synth`, on a worker thread. Every action is a script command
//! (pattern_view.h); a test replays a session and compares its files with the verbs'.

#include <future>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "depict/drawing/drawing.h"
#include "depict/synth/analysis.h"
#include "depict/synth/synthesis.h"
#include "history.h"

namespace depict::studio {

class PatternTool {
  public:
    PatternTool(drawing::Drawing reference, std::string name);
    ~PatternTool();
    PatternTool(const PatternTool&) = delete;
    PatternTool& operator=(const PatternTool&) = delete;

    // [SECTION] Changes: false (and error()) for a bad value, nothing changed; all undoable
    void set_reference(drawing::Drawing d, std::string name);
    //! \brief Draw the reference by hand: a black stroke through `points`, `width` wide.
    bool reference_stroke(const std::vector<glm::vec2>& points, float width);
    //! \brief scale (ε of the analysis), fit (skeleton|outline), rings (1..5), variation
    //! ([0, 1]), seed, orient (on|off): depict synth's options.
    bool set_option(const std::string& name, const std::string& value);
    //! \brief Add a closed ring to the region (a ring inside another is a hole).
    bool region(const std::vector<glm::vec2>& ring);
    //! \brief The target is a path (1D: elements in a chain along it).
    bool path(const std::vector<glm::vec2>& points);
    //! \brief The target is a width×height rectangle.
    bool rect(int width, int height);
    bool clear_target();
    bool undo() { return step(true); }
    bool redo() { return step(false); }
    bool can_undo() const { return history_.can_undo(); }
    bool can_redo() const { return history_.can_redo(); }

    // [SECTION] Results
    struct Result {
        std::optional<synth::Analysis> analysis;
        drawing::Drawing pattern;  //!< empty without a target
        nlohmann::json report;     //!< depict synth --report's (timings left out)
        std::string error;
        double ms = 0;
        int serial = 0;
    };
    //! \brief The current result, computed now when needed (scripts, saves).
    const Result& result();
    //! \brief The window's view: the latest finished result (null before the first).
    const Result* shown();
    bool busy() const { return job_.valid(); }
    bool settled() const { return !stale_ && !job_.valid(); }

    //! \brief The synthesised pattern, as `depict synth -o` writes it (.svg or .png).
    void save(const std::string& path);
    //! \brief The analysis picture, as `depict analyze -o` writes it (.svg or .png).
    void save_analysis(const std::string& path);
    void save_report(const std::string& path);
    //! \brief The reference drawing itself (after strokes drawn by hand), as SVG.
    void save_reference(const std::string& path);

    const drawing::Drawing& reference() const { return s_.reference; }
    //! \brief The target as a drawing on the reference's canvas: the region's rings (closed
    //! strokes) or the path (one stroke); empty for a rectangle or no target.
    drawing::Drawing target_drawing() const;
    bool has_target() const { return s_.kind != Kind::None; }
    const std::string& name() const { return s_.name; }
    const std::string& error() const { return error_; }
    double scale() const { return s_.scale; }
    const std::string& fit() const { return s_.fit; }
    int rings() const { return s_.rings; }
    double variation() const { return s_.variation; }
    std::uint64_t seed() const { return s_.seed; }
    bool orient() const { return s_.orient; }

  private:
    enum class Kind { None, Region, Path, Rect };
    struct State {
        drawing::Drawing reference;
        std::string name;
        double scale = 10, variation = 0;
        std::string fit = "skeleton";
        int rings = 2;
        std::uint64_t seed = 1;
        bool orient = false;
        Kind kind = Kind::None;
        std::vector<std::vector<glm::vec2>> lines;  //!< region rings, or the path
        int rect_w = 0, rect_h = 0;
    };
    bool fail(const std::string& why);
    void commit(State next);
    bool step(bool back);
    static drawing::Drawing target_of(const State& s);
    static Result compute(const State& s);
    void take(Result r);

    State s_;
    History<State> history_;
    std::string error_;
    std::optional<Result> result_;
    int serial_ = 0;
    bool stale_ = true;
    std::future<Result> job_;
};

}  // namespace depict::studio
