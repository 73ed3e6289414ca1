#pragma once
//! \file ε-lines (thesis ch. 7.1.3): lines that do not fold onto themselves at the scale ε,
//! each with a hull (the extremal points of the lines it represents along its normals, ch.
//! 7.2.2) and per-sample attributes. The clustering works on these.

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <vector>

#include "depict/drawing/drawing.h"

namespace depict::simplify {

struct EpsLine {
    std::vector<glm::vec2> p;                   //!< centre line, regularly sampled
    std::vector<glm::vec2> hull_pos, hull_neg;  //!< l⁺(x), l⁻(x) per sample
    std::vector<glm::vec3> lab;                 //!< colour per sample (CIELAB)
    std::vector<float> width;                   //!< stroke width per sample
    float alpha = 1.0f;                         //!< opacity of the first input line
    bool closed = false;
    float weight = 1.0f;       //!< how many input lines it stands for (or user weights)
    int set = 0;               //!< over-sketching: 0 the drawing, 1 the new stroke
    std::vector<int> members;  //!< indices of the input ε-lines it represents
    int stroke = -1;           //!< input ε-lines: index of the drawing stroke it comes from
    int left = -1, right = -1; //!< history: the two ε-lines merged into this one (−1: input)
    glm::vec2 lo{0.0f}, hi{0.0f};  //!< bounding box of the hull

    std::size_t size() const { return p.size(); }
    float length() const;
    void update_bounds();
};

//! \brief True when the polyline folds at the scale ε: two samples closer than ε whose arc
//! distance along the line exceeds 1.5 ε (a curve of radius ≥ ε never does; a fold or a
//! hairpin tighter than about 0.8 ε does). Arc distance is cyclic on closed lines.
bool folds(const std::vector<glm::vec2>& p, bool closed, float eps);

//! \brief Resample the strokes of `d` listed in `which` regularly (Catmull-Rom, step ≈ ε/5)
//! and split them into ε-lines where they fold (ch. 7.3.1: follow the line and cut it as soon
//! as it comes back within ε of itself). Lines whose ends are closer than ε and that do not
//! fold are closed (ch. 7.2.4). Zero-length strokes become one-sample ε-lines.
std::vector<EpsLine> to_epsilon_lines(const drawing::Drawing& d, const std::vector<int>& which,
                                      float eps);

}  // namespace depict::simplify
