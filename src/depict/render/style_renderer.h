#pragma once
//! \file Every renderer behind one call, as `depict render`, the studio and the Python package
//! draw: the style picks toon / Lambert / Phong, X-Toon, a dynamic pattern (halftone, hatching,
//! paper, with mesh lines over it when the style asks) or painterly; frames follow each other
//! (painterly strokes age, patterns track the motion, X-Toon's motion map compares with the
//! previous frame), and restart() makes the next frame a first frame again.

#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "depict/core/binary.h"
#include "depict/image/image.h"
#include "depict/mesh/mesh.h"
#include "depict/render/painterly/painterly.h"
#include "depict/render/passes.h"
#include "depict/render/patterns/pattern_renderer.h"
#include "depict/scene/camera.h"
#include "depict/scene/style.h"

namespace depict::render {

//! \brief What the last frame measured.
struct FrameStats {
    std::vector<PainterlyStats> painterly;  //!< painterly: per layer
    bool tracked = false;                   //!< patterns after the first frame: `step` is set
    PatternAnimator::Step step;             //!< patterns: the sliding per object
    std::size_t line_strokes = 0;           //!< mesh lines drawn over a pattern
    bool held = false;  //!< on twos: the marks of the last key frame, held (not re-laid)
};

//! \brief The report of a frame, as `depict render --report` writes it: for patterns the
//! sliding per object (tracked, shower door, no scale; `names` the mesh's object names), for
//! painterly the strokes per layer (sliding_report is null before a pattern is tracked).
nlohmann::json sliding_report(const FrameStats& st, const std::vector<std::string>& names);
nlohmann::json painterly_report(const FrameStats& st);

//! \brief \throw InputError when `style`'s renderer rejects it (no GL needed).
void check_style(const scene::Style& style);
//! \brief The passes (render/passes.h) `style`'s renderer makes, in their order: the colour
//! passes bottom to top (surface, marks, strokes1…, lines_K for each nature the style draws),
//! then the data passes. No GL needed. \throw InputError for a bad style.
std::vector<std::string> pass_names(const scene::Style& style);
//! \brief How many frames before a drawn frame a replay must be exact for `style` (painterly:
//! aging_frames + 2, since a stroke fading out is drawn as it last looked; others 0).
int exact_replay_frames(const scene::Style& style);

class StyleRenderer {
  public:
    //! \brief Parse the style and set its renderer up for `mesh` at width×height (needs a GL
    //! context current). \throw InputError for a bad style.
    StyleRenderer(const mesh::TriangleMesh& mesh, const scene::Style& style, std::uint64_t seed,
                  int width, int height);
    ~StyleRenderer();
    StyleRenderer(const StyleRenderer&) = delete;
    StyleRenderer& operator=(const StyleRenderer&) = delete;

    //! \brief The next frame: seen by `cam`, the objects at `models` (empty: where the mesh has
    //! them), lit by `frame_style`'s lights (the style given at construction with its lights
    //! moved, or the style itself). `passes`: the frame's passes too (every one of
    //! pass_names(); the picture returned is the same as without). `relay` false (on twos,
    //! render/sequence.h): the marks of the last frame drawn with `relay` held — painterly
    //! strokes, pattern frames, lines, the X-Toon motion map's previous camera — while the
    //! shading under them follows `cam` and `models` (a first frame always re-lays them).
    image::Image frame(const scene::Camera& cam, const std::vector<glm::mat4>& models,
                       const scene::Style& frame_style, FramePasses* passes = nullptr,
                       bool relay = true);
    //! \brief A deforming mesh's vertices and normals for the next frames (each object's in
    //! the frame its model matrix moves: scene::DeformedPose's local ones), as many as the
    //! mesh's. \throw InternalError on another count.
    void set_vertices(const std::vector<glm::vec3>& positions,
                      const std::vector<glm::vec3>& normals);
    //! \brief The next frame's state without drawing it (replaying the frames before a shard of
    //! a sequence): the pattern frames tracked, the strokes aged, the previous camera kept for
    //! the motion map. `exact`: as frame() leaves it; false: enough for a frame at least
    //! exact_replay_frames() before the next one drawn (painterly: visibility only).
    void replay(const scene::Camera& cam, const std::vector<glm::mat4>& models,
                const scene::Style& frame_style, bool exact = true, bool relay = true);
    //! \brief How many frames before a drawn frame a replay must be exact (0: any).
    int exact_replay_frames() const;
    //! \brief The state frames carry to the next (see the file comment) as bytes, and back.
    //! load_state needs the first frame's camera and objects (the pattern samples are anchored
    //! there). \throw InputError for a damaged state or one of another renderer.
    void save_state(ByteWriter& out) const;
    void load_state(ByteReader& in, const scene::Camera& first_cam,
                    const std::vector<glm::mat4>& first_models);
    //! \brief The next frame is a first frame: strokes born anew, pattern tracking from here.
    void restart();
    //! \brief Frames since construction or restart().
    int frames_drawn() const { return frames_; }
    const FrameStats& stats() const { return stats_; }
    const scene::Style& style() const { return style_; }
    int width() const { return width_; }
    int height() const { return height_; }
    //! \brief Patterns: the surface samples tracked (0 otherwise, or before the first frame).
    std::size_t surface_samples() const;
    //! \brief Patterns: each object's pattern frame, as the last frame laid it (empty otherwise).
    std::vector<PatternFrame> pattern_frames() const;

  private:
    //! What frame() and replay() share: before (returns whether it is a first frame) and after.
    bool begin_frame(const scene::Camera& cam, const std::vector<glm::mat4>& models);
    void end_frame(const scene::Camera& cam, const std::vector<glm::mat4>& models, bool relay);
    struct Impl;
    std::unique_ptr<Impl> impl_;
    scene::Style style_;
    int width_, height_, frames_ = 0;
    FrameStats stats_;
};

}  // namespace depict::render
