#pragma once
//! \file The transform of dynamic 2D patterns (thesis ch. 4.2): samples spread over each
//! object's surface, projected in two consecutive frames; the least-squares 2D similarity
//! (translation, rotation, uniform scale, as one complex number z) that best carries the
//! previous positions onto the current ones, with Horn's symmetric scale; the pattern frame
//! (o, u, v) it updates; the image-to-uv mapping; the level-of-detail fold of the cumulative
//! scale (ch. 4.3.3); and the measured sliding of a pattern over its surface.

#include <complex>
#include <cstdint>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <vector>

#include "depict/core/rng.h"
#include "depict/mesh/mesh.h"
#include "depict/scene/camera.h"

namespace depict::render {

//! \brief p ↦ to + z (p − from), complex multiplication (rotation and uniform scale).
struct Similarity {
    glm::dvec2 from{0.0}, to{0.0};
    std::complex<double> z{1.0, 0.0};
    glm::dvec2 apply(glm::dvec2 p) const;
    double scale() const { return std::abs(z); }
    double angle() const { return std::arg(z); }
    Similarity inverse() const;
};

//! \brief The least-squares similarity from `prev` to `cur` (matched points), optionally
//! weighted, z = (Σ w p·c, Σ w p×c) / Σ w |p|² on centred points, then multiplied by Horn's
//! symmetric factor s = |z|⁻¹ (Σ w |c|² / Σ w |p|²)^½ so that the fit from cur to prev is the
//! inverse. Fewer than one point: the identity; one point: a translation.
Similarity fit_similarity(const std::vector<glm::dvec2>& prev, const std::vector<glm::dvec2>& cur,
                          const std::vector<double>* weights = nullptr, bool symmetric = true);

//! \brief The pattern's frame in image space: o maps to uv (0, 0), o + u to (1, 0), o + v to
//! (0, 1); `scale` is the cumulative scale |u| relative to the start.
struct PatternFrame {
    glm::dvec2 o{0.0}, u{1.0, 0.0}, v{0.0, 1.0};
    double scale = 1.0;
    //! \brief o ← c̄ + z (o − p̄), u ← z u, v ← z v.
    void update(const Similarity& s);
    glm::dvec2 uv(glm::dvec2 q) const;
};

//! \brief The level of detail of ch. 4.3.3: the cumulative scale folded into [1, 2)
//! (s = 2^k · folded), and the blend parameter t between the pattern at `folded` and at
//! `folded` / 2: 0 below s0, 1 above s1, linear between (1 ≤ s0 < s1 ≤ 2).
struct LodBlend {
    double folded = 1.0;
    double t = 0.0;
};
LodBlend lod_blend(double cumulative_scale, double s0 = 1.3, double s1 = 1.7);

struct SurfaceSample {
    glm::vec3 position{0.0f}, normal{0.0f, 0.0f, 1.0f};
    std::uint32_t object = 0;
};

//! \brief Stratified point sampling in the spirit of Nehab & Shilane (2004): candidates drawn
//! uniformly over the surface area (8 per cell face area), at most one kept per cell of a
//! 3D grid of size `cell`, so the samples are spread evenly whatever the triangulation.
std::vector<SurfaceSample> stratified_samples(const mesh::TriangleMesh& m, float cell, Rng& rng);
//! \brief A cell size that gives about `target` samples for the mesh.
float sample_cell_for(const mesh::TriangleMesh& m, int target);

//! \brief A sample seen by a camera: its pixel position (y down) and visibility.
struct Projected {
    glm::dvec2 pixel{0.0};
    bool front = false;  //!< front-facing
    bool in_frustum = false;
    bool before_near = false;  //!< in front of the near plane
};
Projected project(const SurfaceSample& s, const scene::Camera& cam, int width, int height);
//! \brief The same with the camera's projection × view computed once by the caller.
Projected project(const SurfaceSample& s, const scene::Camera& cam, const glm::mat4& view_proj,
                  int width, int height);

//! \brief The image positions of one object's samples in two frames: `strict`, those
//! front-facing and in the frustum in both; `relaxed`, those in front of the near plane and
//! inside the window enlarged `relax` times in both. Each sample is projected once per frame.
//! `prev_model` and `cur_model` place the object in each frame (objects moving on their own,
//! scene/object_motion.h; rigid motions and uniform scales).
//! How the fit weighs the matched samples (ch. 4.2, optional): equally; by how squarely they face
//! the camera (n·v); or by the screen area they stand for (n·v / distance², so near and facing
//! parts of the surface count for what they cover) — the mean over the two frames.
enum class SampleWeights { None, Facing, ProjectedArea };

struct SamplePairs {
    std::vector<glm::dvec2> prev, cur;
    std::vector<double> weight;  //!< empty: equal weights
};
struct SampleMatch {
    SamplePairs strict, relaxed;
};
SampleMatch match_samples(const std::vector<SurfaceSample>& samples, std::uint32_t object,
                          const scene::Camera& prev, const scene::Camera& cur, int width,
                          int height, double relax = 3.0,
                          const glm::mat4& prev_model = glm::mat4(1.0f),
                          const glm::mat4& cur_model = glm::mat4(1.0f),
                          SampleWeights weights = SampleWeights::None);

//! \brief The object's similarity: from the strict pairs (with their weights), or the relaxed
//! ones (equal weights) when fewer than `min_samples` are strict; none: the identity. `used`
//! receives the count.
Similarity fit_object(const SampleMatch& m, int* used = nullptr, int min_samples = 3);
//! \brief match_samples then fit_object.
Similarity object_similarity(const std::vector<SurfaceSample>& samples, std::uint32_t object,
                             const scene::Camera& prev, const scene::Camera& cur, int width,
                             int height, int* used = nullptr, int min_samples = 3,
                             double relax = 3.0);

//! \brief How far the pattern slides over the surface between two frames: for samples visible
//! in both, the distance in pixels between where the transform carries them and where the
//! surface carries them.
struct Sliding {
    double mean = 0, median = 0, p95 = 0;
    int samples = 0;
};
//! \brief The sliding of `s` over matched visible positions (SampleMatch::strict).
Sliding sliding_of(const SamplePairs& visible, const Similarity& s);
Sliding measure_sliding(const std::vector<SurfaceSample>& samples, std::uint32_t object,
                        const scene::Camera& prev, const scene::Camera& cur, int width, int height,
                        const Similarity& s);

}  // namespace depict::render
