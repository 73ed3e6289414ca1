#include "depict/geom/box.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

namespace depict::geom {

double Box::angle() const {
    double t = std::atan2(axis.y, axis.x);
    if (t < 0) t += M_PI;
    if (t >= M_PI) t -= M_PI;
    return t;
}

std::array<glm::dvec2, 4> Box::corners() const {
    const glm::dvec2 a = axis * half_a, b = normal() * half_b;
    return {centre - a - b, centre + a - b, centre + a + b, centre - a + b};
}

double Box::distance(glm::dvec2 p) const {
    const glm::dvec2 d = p - centre;
    const double u = std::max(0.0, std::abs(glm::dot(d, axis)) - half_a);
    const double v = std::max(0.0, std::abs(glm::dot(d, normal())) - half_b);
    return std::sqrt(u * u + v * v);
}

Box fit_box(const std::vector<glm::dvec2>& points) {
    Box b;
    if (points.empty()) return b;
    glm::dvec2 mean(0.0);
    for (const auto& p : points) mean += p;
    mean /= static_cast<double>(points.size());
    double sxx = 0, sxy = 0, syy = 0;
    for (const auto& p : points) {
        const glm::dvec2 d = p - mean;
        sxx += d.x * d.x;
        sxy += d.x * d.y;
        syy += d.y * d.y;
    }
    // Principal axis of the 2×2 covariance, in closed form.
    glm::dvec2 axis(1.0, 0.0);
    if (sxx + syy > 0) {
        const double theta = 0.5 * std::atan2(2.0 * sxy, sxx - syy);
        axis = glm::dvec2(std::cos(theta), std::sin(theta));
    }
    if (axis.x < 0 || (axis.x == 0 && axis.y < 0)) axis = -axis;
    const glm::dvec2 n(-axis.y, axis.x);
    double lo_a = 1e300, hi_a = -1e300, lo_b = 1e300, hi_b = -1e300;
    for (const auto& p : points) {
        const double u = glm::dot(p - mean, axis), v = glm::dot(p - mean, n);
        lo_a = std::min(lo_a, u);
        hi_a = std::max(hi_a, u);
        lo_b = std::min(lo_b, v);
        hi_b = std::max(hi_b, v);
    }
    b.axis = axis;
    b.centre = mean + axis * (0.5 * (lo_a + hi_a)) + n * (0.5 * (lo_b + hi_b));
    b.half_a = 0.5 * (hi_a - lo_a);
    b.half_b = 0.5 * (hi_b - lo_b);
    if (b.half_b > b.half_a) {  // keep A the longer axis
        std::swap(b.half_a, b.half_b);
        b.axis = n;
        if (b.axis.x < 0 || (b.axis.x == 0 && b.axis.y < 0)) b.axis = -b.axis;
    }
    return b;
}

double directed_hausdorff(const Box& a, const Box& b) {
    double d = 0;
    for (const auto& c : a.corners()) d = std::max(d, b.distance(c));
    return d;
}

double centred_hausdorff(const Box& a, const Box& b) {
    Box x = a, y = b;
    x.centre = y.centre = glm::dvec2(0.0);
    return std::max(directed_hausdorff(x, y), directed_hausdorff(y, x));
}

double axis_angle(const Box& a, const Box& b) {
    const double c = std::min(1.0, std::abs(glm::dot(a.axis, b.axis)));
    return std::acos(c);
}

}  // namespace depict::geom
