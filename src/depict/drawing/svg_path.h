#pragma once
//! \file SVG geometry, the parts of the reader that do not need XML: 2D affine transforms (the
//! `transform` attribute), path data (every command of SVG 1.1, relative and absolute, implicit
//! repeats, compact numbers and arc flags), and flattening curves to polylines within a
//! tolerance in output units.

#include <glm/vec2.hpp>
#include <string_view>
#include <vector>

namespace depict::drawing::svg {

//! \brief x' = a x + c y + e, y' = b x + d y + f (SVG's matrix(a b c d e f)).
struct Affine {
    double a = 1, b = 0, c = 0, d = 1, e = 0, f = 0;
    glm::dvec2 apply(glm::dvec2 p) const { return {a * p.x + c * p.y + e, b * p.x + d * p.y + f}; }
    //! \brief This transform applied after `inner`: (this ∘ inner)(p) = this(inner(p)).
    Affine operator*(const Affine& inner) const;
    //! \brief Scale of lengths: sqrt(|det|) (exact for similarities, the mean otherwise).
    double length_scale() const;
    //! \brief Largest stretch of a unit vector (largest singular value).
    double max_stretch() const;
    static Affine translate(double x, double y) { return {1, 0, 0, 1, x, y}; }
    static Affine scale(double sx, double sy) { return {sx, 0, 0, sy, 0, 0}; }
};

//! \brief Parse a `transform` list: matrix, translate, scale, rotate (with an optional centre),
//! skewX, skewY, separated by spaces or commas. \throw InputError (no file) on bad syntax.
Affine parse_transform(std::string_view text);

//! \brief A flattened subpath in output units.
struct Subpath {
    std::vector<glm::dvec2> points;
    bool closed = false;
};

//! \brief Flatten path data `d` transformed by `m`: Béziers are cut into as many uniform pieces
//! as Wang's formula needs to stay within `tolerance`, arcs are sampled so the sagitta stays
//! below it.
//! A closing `Z` sets `closed` without repeating the first point. Subpaths with no drawing
//! command are dropped. \throw InputError (no file) naming the offending character position.
std::vector<Subpath> flatten_path(std::string_view d, const Affine& m, double tolerance);

//! \brief An ellipse arc (centre c, radii rx, ry, x axis rotated by `phi` radians) from angle t0
//! to t1 (radians, either direction), transformed by m and sampled within `tolerance`; the
//! first point is not emitted (the caller has it), the last is.
void flatten_arc(std::vector<glm::dvec2>& out, glm::dvec2 c, double rx, double ry, double phi,
                 double t0, double t1, const Affine& m, double tolerance);

//! \brief Parse a number the SVG way (`1e-3`, `.5`, `-.5e+2`) starting at `pos`, which is
//! advanced past it. Returns false (pos unchanged) when no number starts there.
bool parse_number(std::string_view s, std::size_t& pos, double& value);

}  // namespace depict::drawing::svg
