#pragma once
//! \file Recolouring with a palette (thesis ch. 11.5, future work): associate each pixel with
//! the prototypes, map each prototype's Gaussian onto a target Gaussian, and re-render.
//!
//!  - Association: hard (the prototype at the smallest Mahalanobis distance) or soft (the
//!    posterior of the Gaussian mixture: weight ∝ share · N(c; μ, Σ + δI)^(1/softness)).
//!  - Edits: a target prototype per source prototype (same order), from a second palette file
//!    or from edit operations; the map follows the principal axes, T(c) = μ' + V' S' S⁻¹ Vᵀ
//!    (c − μ), so moving a centre translates its colours, scaling or rotating its axes scales or
//!    rotates them.
//!  - Transfer: prototypes matched to a reference palette's, each mapped with the linear
//!    Monge–Kantorovich (optimal transport) map between Gaussians,
//!    A = Σ⁻½ (Σ½ Σ' Σ½)½ Σ⁻½ (Pitié & Kokaram 2007).
//! Variances are floored at δ (min_variance) and the gain of each map is capped, so a flat
//! region's noise is not amplified without bound.

#include <glm/mat3x3.hpp>
#include <string>
#include <vector>

#include "depict/image/image.h"
#include "depict/palette/palette.h"

namespace depict::palette {

enum class Association { Hard, Soft };
enum class Matching {
    Share,    //!< by lightness rank, weighted by share (dark to dark, light to light)
    Nearest,  //!< each source prototype to the nearest reference mean
};

struct RecolorOptions {
    Association association = Association::Soft;
    double softness = 1.0;         //!< > 1 blends more between prototypes
    double min_variance = 1.0;     //!< δ, squared colour units
    double max_gain = 4.0;         //!< largest stretch a map may apply along any direction
    double alpha_threshold = 0.5;  //!< less opaque pixels are copied unchanged
};

//! \brief c ↦ to_mean + A (c − from_mean) in the palette space.
struct GaussianMap {
    glm::dvec3 from_mean{0}, to_mean{0};
    glm::dmat3 A{1};
    glm::dvec3 apply(const glm::dvec3& c) const { return to_mean + A * (c - from_mean); }
};

GaussianMap axes_map(const Prototype& from, const Prototype& to, const RecolorOptions& o = {});
GaussianMap transport_map(const Prototype& from, const Prototype& to, const RecolorOptions& o = {});

//! \brief The partner in `ref` of each prototype of `src`.
std::vector<int> match_prototypes(const Palette& src, const Palette& ref, Matching m);

//! \brief Association weights of colour `c` (in the palette space) to each prototype.
std::vector<double> associate(const Palette& p, const glm::dvec3& c, const RecolorOptions& o);

//! \brief Re-render `img`: every visible pixel c becomes Σ wᵢ Tᵢ(c).
image::Image recolor(const image::Image& img, const Palette& from,
                     const std::vector<GaussianMap>& maps, const RecolorOptions& o = {});

//! \brief An edit of one prototype: "hex=#rrggbb", "lightness=+10", "chroma=1.2",
//! "hue=+30" (degrees about the lightness axis, centre and axes), "scale=1.5" (spread),
//! "shift=dL,da,db". \throw InputError naming the edit.
void apply_edit(Prototype& p, color::Space space, const std::string& op);

//! \brief A recolouring decided: the target palette and one map per source prototype, as
//! `depict recolor`, the studio and the Python package build it.
struct RecolorPlan {
    Palette target;
    std::vector<GaussianMap> maps;
    std::vector<std::string> warnings;  //!< an edit whose term names no prototype
};
//! \brief Source prototype i to `to`'s prototype i (same space and count; `to_name` names it in
//! errors). \throw InputError.
RecolorPlan plan_to(const Palette& from, const Palette& to, const RecolorOptions& o,
                    const std::string& to_name);
//! \brief Edits "K:NAME=VALUE" with K a prototype number (1-based) or a basic colour term (every
//! prototype that term names), applied to a copy of `from` (apply_edit). \throw InputError.
RecolorPlan plan_edits(const Palette& from, const std::vector<std::string>& edits,
                       const RecolorOptions& o);
//! \brief Each source prototype transported onto its partner in `reference` (match_prototypes).
RecolorPlan plan_like(const Palette& from, const Palette& reference, Matching m,
                      const RecolorOptions& o);

}  // namespace depict::palette
