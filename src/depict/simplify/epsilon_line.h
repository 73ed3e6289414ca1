#pragma once
//! \file ε-lines (thesis ch. 7.1.3): lines that do not fold onto themselves at the scale ε,
//! each with a hull (the extremal points of the lines it represents along its normals, ch.
//! 7.2.2) and per-sample attributes. The clustering works on these.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <memory>
#include <vector>

#include "depict/drawing/drawing.h"

namespace depict::simplify {

//! Sampling step of ε-lines, as a fraction of ε: every distance test is resolved to it.
constexpr float kStep = 0.3f;

struct EpsLine {
    std::vector<glm::vec2> p;                   //!< centre line, regularly sampled
    std::vector<glm::vec2> hull_pos, hull_neg;  //!< l⁺(x), l⁻(x) per sample
    std::vector<glm::vec3> lab;                 //!< colour per sample (CIELAB)
    std::vector<float> width;                   //!< stroke width per sample
    float alpha = 1.0f;                         //!< opacity of the first input line
    bool closed = false;
    //! Per sample: the weight of the input lines present there (each input line counts 1,
    //! an over-sketched stroke its sketch weight); the blends inside a path follow it.
    std::vector<float> weight;
    int set = 0;                   //!< over-sketching: 0 the drawing, 1 the new stroke
    std::vector<int> members;      //!< indices of the input ε-lines it represents
    int stroke = -1;               //!< input ε-lines: index of the drawing stroke it comes from
    int left = -1, right = -1;     //!< history: the two ε-lines merged into this one (−1: input)
    glm::vec2 lo{0.0f}, hi{0.0f};  //!< bounding box of the hull
    //! The acceleration grid over p, built on first use (a line is tested against many).
    mutable std::shared_ptr<const class SampleGrid> grid_cache;

    std::size_t size() const { return p.size(); }
    float length() const;
    void update_bounds();
};

//! \brief Points binned into square cells (the acceleration grid of ch. 7.3.1): a dense grid
//! over the points' bounding box (counting sort, one allocation), or sorted (cell, index)
//! pairs when the box would hold far more cells than points.
class SampleGrid {
  public:
    SampleGrid(const std::vector<glm::vec2>& points, float cell);
    //! \brief Call f(index) for every point in the cells within `reach` cells of q's (so every
    //! point within reach · cell of q, and some farther).
    template <class F>
    void near(glm::vec2 q, int reach, F f) const {
        const long long cx = cell_coord(q.x - origin_.x), cy = cell_coord(q.y - origin_.y);
        visit(cx - reach, cx + reach, cy - reach, cy + reach, f);
    }
    //! \brief near(), only the cells that overlap the box [lo, hi] (finite): every point
    //! within reach · cell of q and inside the box, and some others.
    template <class F>
    void near_in(glm::vec2 q, int reach, glm::vec2 lo, glm::vec2 hi, F f) const {
        const long long cx = cell_coord(q.x - origin_.x), cy = cell_coord(q.y - origin_.y);
        visit(std::max(cx - reach, cell_coord(lo.x - origin_.x)),
              std::min(cx + reach, cell_coord(hi.x - origin_.x)),
              std::max(cy - reach, cell_coord(lo.y - origin_.y)),
              std::min(cy + reach, cell_coord(hi.y - origin_.y)), f);
    }
    float cell() const { return cell_; }

  private:
    // Every point in the cells [x0, x1] × [y0, y1].
    template <class F>
    void visit(long long x0, long long x1, long long y0, long long y1, F& f) const {
        if (dense_) {
            x0 = std::max(x0, 0LL), x1 = std::min(x1, nx_ - 1);
            y0 = std::max(y0, 0LL), y1 = std::min(y1, ny_ - 1);
            for (long long y = y0; y <= y1; ++y)
                for (long long x = x0; x <= x1; ++x) {
                    const std::size_t c = static_cast<std::size_t>(y * nx_ + x);
                    for (std::uint32_t k = start_[c]; k < start_[c + 1]; ++k)
                        f(static_cast<int>(items_[k]));
                }
            return;
        }
        for (long long y = y0; y <= y1; ++y)
            for (long long x = x0; x <= x1; ++x) {
                const unsigned long long k = key(x, y);
                auto lo = std::lower_bound(entries_.begin(), entries_.end(), std::make_pair(k, 0));
                for (auto it = lo; it != entries_.end() && it->first == k; ++it) f(it->second);
            }
    }
    long long cell_coord(float v) const { return static_cast<long long>(std::floor(v / cell_)); }
    static unsigned long long key(long long x, long long y) {
        return (static_cast<unsigned long long>(x) * 0x9E3779B97F4A7C15ull) ^
               (static_cast<unsigned long long>(y) + 0x632BE59BD9B4E019ull);
    }
    float cell_;
    glm::vec2 origin_{0.0f};
    bool dense_ = false;
    long long nx_ = 0, ny_ = 0;
    std::vector<std::uint32_t> start_, items_;
    std::vector<std::pair<unsigned long long, int>> entries_;
};

//! \brief The cached grid of l's samples with cell `cell` (built when missing or different).
const SampleGrid& grid_of(const EpsLine& l, float cell);

//! \brief The line's direction at sample i: the chord from two samples before it to two after
//! (cyclic on closed lines, clamped at an open line's ends); not normalised.
glm::vec2 tangent_at(const std::vector<glm::vec2>& p, bool closed, std::size_t i);

//! Arc (in ε) after which a line coming back across itself crosses instead of folding: a loop
//! of circumference 8 ε turns by 90° between chords of ε, the fitted lines' bound.
constexpr float kCrossingArc = 8.0f;

//! \brief The cosine below which two lines cross for crosses_cos(): cos(crossing_angle), or −1
//! (never) for crossing_angle ≥ 90.
inline float crossing_cos(float crossing_angle) {
    return crossing_angle < 90.0f ? std::cos(crossing_angle * 3.14159265358979f / 180.0f) : -1.0f;
}

//! \brief True when two directions cross: the lines they give (whichever way each runs) meet
//! at more than the angle whose cosine is `c` (crossing_cos()); never for c < 0 or a zero
//! direction.
inline bool crosses_cos(glm::vec2 ta, glm::vec2 tb, float c) {
    if (c < 0.0f) return false;
    const float aa = ta.x * ta.x + ta.y * ta.y, bb = tb.x * tb.x + tb.y * tb.y;
    const float d = ta.x * tb.x + ta.y * tb.y;
    return aa > 0.0f && bb > 0.0f && d * d < aa * bb * c * c;
}

//! \brief crosses_cos() for an angle in degrees (never for crossing_angle ≥ 90).
inline bool crosses(glm::vec2 ta, glm::vec2 tb, float crossing_angle) {
    return crosses_cos(ta, tb, crossing_cos(crossing_angle));
}

//! \brief True when the polyline folds at the scale ε: two samples closer than ε whose arc
//! distance along the line exceeds 1.5 ε (a curve of radius ≥ ε never does; a fold or a
//! hairpin tighter than about 0.8 ε does). Arc distance is cyclic on closed lines.
//! `part` and `verbatim` (optional): pairs of samples within one part marked verbatim are
//! skipped (a piece copied from an ε-line does not fold on itself). `crossing_angle` < 90:
//! where the line comes back across itself — its directions at the two samples crossing at
//! more than that (crosses()) — after more than kCrossingArc ε of arc, it crosses, which is
//! not a fold: a loop or a figure of eight drawn in one line stays one line, while a curl
//! tighter than that (a hook at a stroke's end) still folds. 90 takes every return as a fold,
//! as the thesis.
bool folds(const std::vector<glm::vec2>& p, bool closed, float eps,
           const std::vector<int>* part = nullptr, const std::vector<char>* verbatim = nullptr,
           float crossing_angle = 90.0f);

//! \brief The corners of a regularly sampled line (step kStep · ε): samples where the chords
//! of 1.2 ε of arc before and after (from the samples next to it) turn by more than
//! `angle_deg`, each the sharpest turn within 1.2 ε of it. None when angle_deg ≥ 180; none
//! within 1.5 ε of an open line's ends.
std::vector<char> corners(const std::vector<glm::vec2>& p, bool closed, float angle_deg);

//! \brief True when the line has a corner sharper than `angle_deg` (corners() not empty), found
//! without listing them.
bool has_corner(const std::vector<glm::vec2>& p, bool closed, float angle_deg);

//! \brief Resample the strokes of `d` listed in `which` regularly (Catmull-Rom, step kStep · ε)
//! and split them into ε-lines where they fold (ch. 7.3.1: follow the line and cut it as soon
//! as it comes back within ε of itself) and at corners sharper than `corner_angle` degrees
//! (corners(); 180 keeps them, as the thesis). Lines whose ends are closer than ε and that do
//! not fold are closed (ch. 7.2.4); a closed line with corners is cut at each. Zero-length
//! strokes become one-sample ε-lines. `crossing_angle`: a stroke that crosses itself at more
//! than that is not cut there (folds()); 90 cuts it, as the thesis.
std::vector<EpsLine> to_epsilon_lines(const drawing::Drawing& d, const std::vector<int>& which,
                                      float eps, float corner_angle = 180.0f,
                                      float crossing_angle = 90.0f);

}  // namespace depict::simplify
