#pragma once
//! \file A shot rendered as a sequence, whole or in shards: frames A..B of N come out byte for
//! byte as the same frames of one run from frame 0, because the state frames carry (painterly
//! strokes' ages, the pattern frames and their level of detail, the motion map's previous
//! camera) is replayed without drawing from frame 0, or loaded from a checkpoint a run saved.
//!
//! A checkpoint (`depict render --save-state F`) is a small binary file: "depict-state\n", a
//! format number, a JSON header (what it was made from: depict's version, the renderer, hashes
//! of the mesh, the style and the shot, the seed, the size, the frame it continues at), the
//! renderer's state, and an FNV-1a checksum of all before it. Loading one made from anything
//! else is refused, naming what differs.

#include <cstdint>
#include <memory>
#include <string>

#include "depict/image/image.h"
#include "depict/mesh/mesh.h"
#include "depict/render/style_renderer.h"
#include "depict/scene/shot.h"
#include "depict/scene/style.h"

namespace depict {
class Progress;
}

namespace depict::render {

//! \brief Frames first..last (inclusive) of a shot.
struct FrameRange {
    int first = 0, last = 0;
    int count() const { return last - first + 1; }
    //! \brief "A:B" (inclusive; either side may be left out: "A:" to the end, ":B" from 0) or
    //! "A" alone, within frames 0..frames−1. \throw InputError naming `option`.
    static FrameRange parse(const std::string& spec, int frames,
                            const char* option = "--frame-range");
};

//! \brief Stop-motion timing (thesis ch. 5.2, "on 2", "on 4"): the camera and the objects move
//! every frame, but the marks (painterly strokes, pattern frames, lines, the X-Toon motion map)
//! are re-laid only on key frames and held in between, as animators draw.
struct Timing {
    int on = 1;              //!< re-lay every `on` frames (1: every frame, today's output)
    bool automatic = false;  //!< on auto: re-lay once the surface slipped `slip_px` since the key
    float slip_px = 3.0f;    //!< on auto: how far (pixels) the held marks may fall behind
    int max_hold = 4;        //!< on auto: held at most this many frames (on 4 at the slowest)
    //! A timing from a later frame on (the shots of a sequence): the frame it starts at is a
    //! key frame; in order of `from`.
    struct Change {
        int from = 0, on = 1;
        bool automatic = false;
    };
    std::vector<Change> changes;
    //! \brief "1" … "8", "auto", or a list of them for the shots of a sequence, each after the
    //! first with the frame it starts at: "2,1@48,auto@96". \throw InputError naming `option`.
    static Timing parse(const std::string& spec, const char* option = "--on");
    std::string describe() const;  //!< the spec, normalised: "1", "2", "auto", "2,1@48"
};

//! \brief Which frames of `shot` re-lay the marks under `timing` (frame 0 always), the mesh
//! seen at width×height: on N every Nth; on auto when a corner of an object's bounding box has
//! moved more than slip_px on screen since the last key frame, or after max_hold frames.
std::vector<bool> key_frames(const scene::Shot& shot, const mesh::TriangleMesh& mesh,
                             const Timing& timing, int width, int height);

class SequenceRenderer {
  public:
    //! \brief The renderer for `style` (a GL context must be current) and the shot it follows.
    //! \throw InputError for a bad style.
    SequenceRenderer(const mesh::TriangleMesh& mesh, const scene::Style& style, std::uint64_t seed,
                     int width, int height, scene::Shot shot, Timing timing = {});
    ~SequenceRenderer();

    //! \brief The frame render_next() draws.
    int next_frame() const { return renderer_.frames_drawn(); }
    //! \brief Replay the state up to `frame` (next_frame() ≤ frame ≤ the shot's frames) without
    //! drawing, exact where a drawn frame needs it (`exact_tail`; false: visibility only, a
    //! state to continue a replay from, whose frames can be drawn from exact_replay_frames()
    //! frames on). `progress` (may be null) advances a unit per frame replayed. Returns the
    //! seconds it took.
    //! \throw InputError for a frame before next_frame(), or one to draw too soon after a
    //! state saved without its exact tail.
    double replay_to(int frame, Progress* progress = nullptr, bool exact_tail = true);
    //! \brief Get ready to draw from frame `first`: continue from the checkpoint `state` when
    //! one is given ("" for frame 0). Returns how many frames replay_to(first) will replay.
    //! \throw InputError as load_state, or for a state past `first`.
    int start_at(int first, const std::string& state);
    //! \brief Draw frame next_frame(), and its passes when `passes` is given.
    //! \throw InputError past the shot's last frame.
    image::Image render_next(FramePasses* passes = nullptr);
    const FrameStats& stats() const { return renderer_.stats(); }
    const StyleRenderer& renderer() const { return renderer_; }
    const scene::Shot& shot() const { return shot_; }
    //! \brief Whether frame i re-lays the marks (key_frames()).
    bool is_key(int i) const { return keys_.at(static_cast<std::size_t>(i)); }
    const Timing& timing() const { return timing_; }

    //! \brief Write the state (continuing at next_frame()) to `path`, atomically.
    void save_state(const std::string& path) const;
    //! \brief Continue from a state `path` holds. \throw InputError for a file that is not one,
    //! is damaged, or was made from another version, renderer, mesh, style, seed, size or shot.
    void load_state(const std::string& path);
    //! \brief The bytes save_state writes, and load_state from bytes (`path` names them in
    //! messages): a scene's states, one a style, in one file (render/scene_renderer.h).
    std::string state_bytes(const std::string& path) const;
    void load_state_bytes(const std::string& bytes, const std::string& path);

  private:
    //! A deforming mesh's vertices at frame i handed to the renderer.
    void deform(int i);
    nlohmann::json header() const;
    const mesh::TriangleMesh& mesh_;
    StyleRenderer renderer_;
    scene::Style style_;
    scene::Shot shot_;
    //! \throw InputError when `frame` needs looks a replay without its exact tail left out.
    void check_drawable(int frame) const;
    std::uint64_t seed_;
    Timing timing_;
    std::vector<bool> keys_;
    int inexact_at_ = -1;  //!< the frame of a state replayed without its exact tail (-1: none)
    //! The key frame whose marks frame i holds (i itself when it is one).
    int key_of(int i) const;
};

//! \brief How many frames a sequence at frame `next` (continued from the file `state`)
//! replays to draw from `first`. \throw InputError when the state is past it.
int frames_before(int next, int first, const std::string& state);

//! \brief A hash of the mesh's geometry and objects (what a render state depends on).
std::uint64_t mesh_fingerprint(const mesh::TriangleMesh& mesh);
//! \brief A hash of a style as the renderers read it (its document, samples and renderer).
std::uint64_t style_fingerprint(const scene::Style& style);

}  // namespace depict::render
