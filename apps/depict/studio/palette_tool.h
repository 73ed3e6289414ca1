#pragma once
//! \file The studio's palette tool without its window (thesis ch. 11): a picture's palette
//! extracted at the sliders' options, edited prototype by prototype or transferred from another
//! picture, and the recoloured picture — the library calls of `depict palette` and `depict
//! recolor`, on a worker thread so that the window never waits. Every action is a script
//! command (palette_view.h), so a test replays a session and compares its files with the verbs'.

#include <atomic>
#include <future>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "../palette_args.h"
#include "depict/image/image.h"
#include "depict/palette/palette.h"
#include "depict/palette/recolor.h"
#include "history.h"

namespace depict::studio {

class PaletteTool {
  public:
    //! \brief A picture (PNG or JPEG). \throw InputError naming the file.
    static image::Image read(const std::string& path);
    PaletteTool(image::Image picture, std::string name);
    ~PaletteTool();
    PaletteTool(const PaletteTool&) = delete;
    PaletteTool& operator=(const PaletteTool&) = delete;

    // [SECTION] Parameters and edits: false (and error()) for a bad value, nothing changed
    //! \brief An extraction option as `depict palette` spells it without the dashes: tolerance,
    //! sigma-d, sigma-r, metric, kernel, speedup, merge-fraction, max-colors, keep-terms-apart
    //! (on|off), background, background-tolerance, max-pixels.
    bool set_option(const std::string& name, const std::string& value);
    const cli::PaletteArgs& args() const { return args_; }
    //! \brief Edit prototype `which` (a number from 1, or a basic colour term): NAME=VALUE as
    //! `depict recolor --edit` takes it (hex, lightness, chroma, hue, scale, shift). Checked
    //! against the current palette (waits for it).
    bool edit(const std::string& which, const std::string& name, const std::string& value);
    const std::vector<std::string>& edits() const { return edits_; }
    //! \brief Take the colours of another picture (`depict recolor --like`); "" ends it.
    bool transfer(const std::string& path);
    const std::string& transfer_source() const { return like_name_; }
    bool undo() { return step(true); }
    bool redo() { return step(false); }
    bool can_undo() const { return history_.can_undo(); }
    bool can_redo() const { return history_.can_redo(); }

    // [SECTION] Results
    struct Result {
        std::shared_ptr<const palette::Extraction> extraction;
        palette::RecolorPlan plan;
        image::Image recolored;
        std::string error;  //!< the extraction or recolouring failed (the rest is empty)
        double ms = 0;
        int serial = 0;  //!< counts the results taken (a view uploads its pictures once each)
    };
    //! \brief The current result, computed now when needed (the scripts' and saves' view).
    const Result& result();
    //! \brief The window's view: the latest finished result (null before the first), never
    //! waiting; a change starts the work on a worker thread.
    const Result* shown();
    bool busy() const { return job_.valid(); }
    bool settled() const { return !stale_ && !job_.valid(); }
    //! \brief Rows of the mean shift done and to do (the progress bar while stage 1 runs).
    std::size_t rows_done() const { return rows_done_.load(); }
    std::size_t rows_total() const { return rows_total_.load(); }

    //! \brief The palette file (.json, .gpl, .css) `depict palette -o` writes for these options.
    void save_palette(const std::string& path);
    //! \brief The edited palette, as `depict recolor --target-palette` writes it (.json).
    void save_target(const std::string& path);
    //! \brief The recoloured picture, as `depict recolor -o` writes it (.png).
    void save_recolored(const std::string& path);
    //! \brief The swatch (.png or .svg), the segmentation or the scatter (.png), as `depict
    //! palette --swatch / --segmentation / --scatter` write them.
    void save_picture(const std::string& kind, const std::string& path);

    const image::Image& picture() const { return picture_; }
    const std::string& name() const { return name_; }
    const std::string& error() const { return error_; }
    int revision = 0;  //!< each change counts one

  private:
    bool fail(const std::string& why);
    void changed();
    struct State {
        cli::PaletteArgs args;
        std::vector<std::string> edits;
        std::string like_name;
        std::shared_ptr<const image::Image> like;
    };
    State state() const;
    void restore(const State& s);
    bool step(bool back);
    std::function<Result()> job();
    void take(Result r);

    image::Image picture_;
    std::shared_ptr<const image::Image> picture_shared_;
    std::string name_, error_;
    cli::PaletteArgs args_;
    std::vector<std::string> edits_;
    std::string like_name_;
    std::shared_ptr<const image::Image> like_;
    History<State> history_;

    // The extractions last made (the picture's and the reference's), by their options: an edit
    // only recolours.
    struct Cache {
        std::string key;
        std::shared_ptr<const palette::Extraction> extraction;
    };
    std::shared_ptr<Cache> cache_ = std::make_shared<Cache>(),
                           like_cache_ = std::make_shared<Cache>();
    std::optional<Result> result_;
    int serial_ = 0;
    bool stale_ = true;
    std::future<Result> job_;
    std::atomic<std::size_t> rows_done_{0}, rows_total_{0};
};

}  // namespace depict::studio
