#include "depict/geom/delaunay.h"

#include <algorithm>
#include <boost/polygon/voronoi.hpp>
#include <cmath>
#include <glm/geometric.hpp>
#include <map>

namespace depict::geom {
namespace {

using VPoint = boost::polygon::point_data<int>;

}  // namespace

Triangulation delaunay(const std::vector<glm::dvec2>& points) {
    Triangulation out;
    if (points.size() < 2) return out;
    glm::dvec2 lo = points[0], hi = points[0];
    for (const auto& p : points) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    const double extent = std::max({hi.x - lo.x, hi.y - lo.y, 1e-12});
    const double scale = static_cast<double>(1 << 28) / extent;  // |coordinates| < 2^28
    std::vector<VPoint> vp;
    std::vector<int> input_of;  // vp index -> first input index with that position
    std::map<std::pair<int, int>, int> seen;
    std::vector<int> unique_of(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
        const int x = static_cast<int>(std::lround((points[i].x - lo.x) * scale));
        const int y = static_cast<int>(std::lround((points[i].y - lo.y) * scale));
        auto [it, fresh] = seen.emplace(std::make_pair(x, y), static_cast<int>(vp.size()));
        if (fresh) {
            vp.emplace_back(x, y);
            input_of.push_back(static_cast<int>(i));
        }
        unique_of[i] = it->second;
    }
    if (vp.size() < 2) return out;
    boost::polygon::voronoi_diagram<double> vd;
    boost::polygon::construct_voronoi(vp.begin(), vp.end(), &vd);
    // Edges: each primary Voronoi edge separates two cells = one Delaunay edge.
    for (const auto& e : vd.edges()) {
        if (!e.is_primary()) continue;
        const int a = input_of[e.cell()->source_index()];
        const int b = input_of[e.twin()->cell()->source_index()];
        if (a < b) out.edges.emplace_back(a, b);
    }
    std::sort(out.edges.begin(), out.edges.end());
    out.edges.erase(std::unique(out.edges.begin(), out.edges.end()), out.edges.end());
    // Triangles: each Voronoi vertex is the circumcentre of the cells around it (a fan when
    // more than three are cocircular).
    for (const auto& v : vd.vertices()) {
        std::vector<int> ring;
        const auto* e = v.incident_edge();
        do {
            ring.push_back(input_of[e->cell()->source_index()]);
            e = e->rot_next();
        } while (e != v.incident_edge());
        for (std::size_t k = 1; k + 1 < ring.size(); ++k)
            out.triangles.push_back({ring[0], ring[k], ring[k + 1]});
    }
    return out;
}

std::vector<std::pair<int, int>> unskewed_edges(const std::vector<glm::dvec2>& points,
                                                const Triangulation& t, double max_angle) {
    std::vector<std::pair<int, int>> out;
    const double cmin = std::cos(max_angle);
    for (const auto& tri : t.triangles) {
        bool skewed = false;
        for (int k = 0; k < 3 && !skewed; ++k) {
            const glm::dvec2 p = points[static_cast<std::size_t>(tri[k])];
            const glm::dvec2 u = points[static_cast<std::size_t>(tri[(k + 1) % 3])] - p;
            const glm::dvec2 w = points[static_cast<std::size_t>(tri[(k + 2) % 3])] - p;
            const double lu = glm::length(u), lw = glm::length(w);
            if (lu <= 0 || lw <= 0) {
                skewed = true;
                break;
            }
            if (glm::dot(u, w) / (lu * lw) < cmin) skewed = true;  // angle > max_angle
        }
        if (skewed) continue;
        for (int k = 0; k < 3; ++k) {
            int a = tri[k], b = tri[(k + 1) % 3];
            if (a > b) std::swap(a, b);
            out.emplace_back(a, b);
        }
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
}

}  // namespace depict::geom
