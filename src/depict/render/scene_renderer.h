#pragma once
//! \file A shot whose objects have styles of their own (a scene document, scene/
//! scene_document.h): each style renders the whole mesh (so every object hides what it hides,
//! whatever its style), and the frame takes each pixel from the styles whose objects cover it,
//! weighted by their antialiased coverage. Where no object covers a pixel, the style of the
//! nearest group within the halo (the highest layer first) gives it, so its lines and painted
//! strokes that reach past its objects' edge onto the background stay.
//!
//! With one style it is that style's SequenceRenderer, byte for byte.

#include <memory>
#include <string>
#include <vector>

#include "depict/image/image.h"
#include "depict/mesh/mesh.h"
#include "depict/render/sequence.h"
#include "depict/scene/scene_document.h"
#include "depict/scene/shot.h"

namespace depict::render {

//! \brief Combine the pictures of the styles (one per StyleAssignment style) for one frame:
//! `coverage` holds, per group, its objects' coverage of each pixel (0–1, summing to at most 1).
//! No GL needed. \throw InternalError for mismatched sizes.
image::Image composite_styles(const std::vector<image::Image>& pictures,
                              const std::vector<std::vector<float>>& coverage,
                              const scene::StyleAssignment& assignment, int halo_px);

//! \brief The halo a scene uses at width×height when its document gives none: 1.5 % of the
//! picture's smaller side, at least 3 pixels.
int default_halo_px(int width, int height);

//! \brief Each style group's antialiased coverage of the picture (the mesh drawn as the
//! renderers draw it, an object writing 1 into its group's channel, four groups a draw, with the
//! styles' most samples). Needs a GL context.
class CoverageRenderer {
  public:
    CoverageRenderer(const mesh::TriangleMesh& mesh, const scene::StyleAssignment& assignment,
                     int width, int height);
    ~CoverageRenderer();
    CoverageRenderer(const CoverageRenderer&) = delete;
    CoverageRenderer& operator=(const CoverageRenderer&) = delete;
    //! \brief Per group, its coverage of each pixel (top row first), seen by `cam`, the objects
    //! at `models` (empty: where the mesh has them).
    const std::vector<std::vector<float>>& draw(const scene::Camera& cam,
                                                const std::vector<glm::mat4>& models);
    const std::vector<std::vector<float>>& coverage() const { return coverage_; }
    //! \brief A deforming mesh's vertices and normals for the next draws (StyleRenderer's).
    void set_vertices(const std::vector<glm::vec3>& positions,
                      const std::vector<glm::vec3>& normals);

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
    std::vector<std::vector<float>> coverage_;
    int width_, height_;
};

class SceneRenderer {
  public:
    //! \brief The renderers of `assignment`'s styles (a GL context must be current) for the shot
    //! they all follow. \throw InputError for a bad style.
    SceneRenderer(const mesh::TriangleMesh& mesh, const scene::StyleAssignment& assignment,
                  std::uint64_t seed, int width, int height, const scene::Shot& shot,
                  Timing timing = {});
    ~SceneRenderer();
    SceneRenderer(const SceneRenderer&) = delete;
    SceneRenderer& operator=(const SceneRenderer&) = delete;

    //! \brief Whether several styles are composited (else it is one SequenceRenderer).
    bool composited() const { return sequences_.size() > 1 || assignment_.groups.size() > 1; }
    int next_frame() const { return sequences_.front()->next_frame(); }
    //! \brief As SequenceRenderer::start_at (a state save_state wrote).
    int start_at(int first, const std::string& state);
    //! \brief The state every style's sequence carries to the next frame, in one file: with one
    //! style SequenceRenderer's own; with several, "depict-scene-state\n", each style's name and
    //! state in turn, and an FNV-1a checksum. \throw InputError as SequenceRenderer's.
    void save_state(const std::string& path) const;
    //! \brief \throw InputError for a file that is not a state of this scene (another set of
    //! styles, or any difference SequenceRenderer::load_state names, with its style).
    void load_state(const std::string& path);
    //! \brief As SequenceRenderer::replay_to, for every style (`progress` a unit a frame).
    double replay_to(int frame, Progress* progress = nullptr);
    //! \brief Draw the next frame; `passes` only with one style. \throw InputError past the
    //! shot's end, or for passes with several styles.
    image::Image render_next(FramePasses* passes = nullptr);
    //! \brief The sequence of style k (0: the only one without a scene document).
    SequenceRenderer& sequence(std::size_t k = 0) { return *sequences_.at(k); }
    const SequenceRenderer& sequence(std::size_t k = 0) const { return *sequences_.at(k); }
    std::size_t style_count() const { return sequences_.size(); }
    const scene::Shot& shot() const { return sequences_.front()->shot(); }
    //! \brief The last frame's coverage of each group (empty with one style).
    const std::vector<std::vector<float>>& coverage() const;

  private:
    scene::StyleAssignment assignment_;
    std::vector<std::unique_ptr<SequenceRenderer>> sequences_;
    int halo_px_;
    std::unique_ptr<CoverageRenderer> coverage_;
};

}  // namespace depict::render
