#include "depict/mesh/curvature.h"

#include <glm/geometric.hpp>

namespace depict::mesh {

std::vector<float> curvature_magnitude(const TriangleMesh& m) {
    const std::size_t n = m.positions.size();
    std::vector<float> sum(n, 0.0f);
    std::vector<float> count(n, 0.0f);
    if (m.normals.size() != n) return sum;
    for (const auto& t : m.triangles)
        for (int k = 0; k < 3; ++k) {
            std::uint32_t i = t[k], j = t[(k + 1) % 3];
            float len = glm::length(m.positions[i] - m.positions[j]);
            if (!(len > 0.0f)) continue;
            float c = glm::length(m.normals[i] - m.normals[j]) / len;
            sum[i] += c, sum[j] += c;
            count[i] += 1.0f, count[j] += 1.0f;
        }
    for (std::size_t i = 0; i < n; ++i) sum[i] = count[i] > 0.0f ? sum[i] / count[i] : 0.0f;
    return sum;
}

}  // namespace depict::mesh
