#include "depict/mesh/abstract_shapes.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

#include "depict/core/error.h"

namespace depict::mesh {
namespace {

glm::vec3 safe_normalize(glm::vec3 v, glm::vec3 fallback) {
    float l = glm::length(v);
    if (!(l > 1e-12f) || !std::isfinite(l)) return fallback;
    return v / l;
}

glm::vec3 mesh_normal(const TriangleMesh& m, std::size_t i) {
    return i < m.normals.size() ? m.normals[i] : glm::vec3(0, 0, 1);
}

// An ellipsoid in the frame (c, axes, semi-axes a): the normal at the radial projection of p is
// the gradient of Σ (x_k / a_k)², i.e. Σ x_k / a_k² · axis_k.
std::vector<glm::vec3> ellipsoid_normals(const TriangleMesh& m, glm::vec3 c,
                                         const glm::vec3 axes[3], glm::vec3 a) {
    std::vector<glm::vec3> out(m.positions.size());
    for (std::size_t i = 0; i < out.size(); ++i) {
        glm::vec3 d = m.positions[i] - c;
        glm::vec3 g(0.0f);
        for (int k = 0; k < 3; ++k) g += glm::dot(d, axes[k]) / (a[k] * a[k]) * axes[k];
        out[i] = safe_normalize(g, mesh_normal(m, i));
    }
    return out;
}

}  // namespace

Abstraction parse_abstraction(const std::string& name) {
    if (name == "none") return Abstraction::None;
    if (name == "smoothed") return Abstraction::Smoothed;
    if (name == "ellipsoid") return Abstraction::Ellipsoid;
    if (name == "ellipsoid-pca") return Abstraction::EllipsoidPca;
    if (name == "cylinder") return Abstraction::Cylinder;
    if (name == "sphere") return Abstraction::Sphere;
    throw InputError("unknown shape abstraction '" + name +
                     "' (valid: none, smoothed, ellipsoid, ellipsoid-pca, cylinder, sphere)");
}

std::vector<glm::vec3> smoothed_normals(const TriangleMesh& m, int iterations, float strength) {
    const std::size_t n = m.positions.size();
    std::vector<glm::vec3> cur(n);
    for (std::size_t i = 0; i < n; ++i) cur[i] = mesh_normal(m, i);
    // One-ring neighbours from the triangles (each edge seen from both ends).
    std::vector<std::uint32_t> start(n + 1, 0), nbr;
    for (const auto& t : m.triangles)
        for (int k = 0; k < 3; ++k) start[t[k] + 1] += 2;
    for (std::size_t i = 0; i < n; ++i) start[i + 1] += start[i];
    nbr.resize(start[n]);
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (const auto& t : m.triangles)
        for (int k = 0; k < 3; ++k) {
            nbr[fill[t[k]]++] = t[(k + 1) % 3];
            nbr[fill[t[k]]++] = t[(k + 2) % 3];
        }
    std::vector<glm::vec3> next(n);
    for (int it = 0; it < iterations; ++it) {
        for (std::size_t i = 0; i < n; ++i) {
            glm::vec3 mean(0.0f);
            for (std::uint32_t k = start[i]; k < start[i + 1]; ++k) mean += cur[nbr[k]];
            std::uint32_t deg = start[i + 1] - start[i];
            glm::vec3 target = deg ? mean / static_cast<float>(deg) : cur[i];
            next[i] = safe_normalize(glm::mix(cur[i], target, strength), cur[i]);
        }
        cur.swap(next);
    }
    return cur;
}

PrincipalFrame principal_frame(const TriangleMesh& m) {
    PrincipalFrame f;
    if (m.positions.empty()) return f;
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const auto& p : m.positions) mean += Eigen::Vector3d(p.x, p.y, p.z);
    mean /= static_cast<double>(m.positions.size());
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (const auto& p : m.positions) {
        Eigen::Vector3d d = Eigen::Vector3d(p.x, p.y, p.z) - mean;
        cov += d * d.transpose();
    }
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
    // Eigen sorts eigenvalues increasing: the principal (largest) axis is the last column.
    for (int k = 0; k < 3; ++k) {
        Eigen::Vector3d v = es.eigenvectors().col(2 - k);
        f.axis[k] = glm::normalize(glm::vec3(float(v.x()), float(v.y()), float(v.z())));
    }
    if (!std::isfinite(f.axis[0].x)) f.axis[0] = {1, 0, 0};
    f.axis[2] = glm::normalize(glm::cross(f.axis[0], f.axis[1]));  // right-handed
    // Centre the box on the extents along each axis, not on the centroid.
    glm::vec3 lo(1e30f), hi(-1e30f);
    for (const auto& p : m.positions)
        for (int k = 0; k < 3; ++k) {
            float t = glm::dot(p, f.axis[k]);
            lo[k] = std::min(lo[k], t);
            hi[k] = std::max(hi[k], t);
        }
    f.center = glm::vec3(0.0f);
    for (int k = 0; k < 3; ++k) f.center += 0.5f * (lo[k] + hi[k]) * f.axis[k];
    f.half_extent = glm::max(0.5f * (hi - lo), glm::vec3(1e-6f));
    return f;
}

std::vector<glm::vec3> abstract_normals(const TriangleMesh& m, Abstraction a, int iterations,
                                        float strength) {
    const std::size_t n = m.positions.size();
    std::vector<glm::vec3> out(n);
    switch (a) {
        case Abstraction::None:
            for (std::size_t i = 0; i < n; ++i)
                out[i] = safe_normalize(mesh_normal(m, i), {0, 0, 1});
            return out;
        case Abstraction::Smoothed:
            return smoothed_normals(m, iterations, strength);
        case Abstraction::Ellipsoid: {
            Bounds b = m.bounds();
            // The ellipsoid through the box's corners encloses it: semi-axes √3 × half extents.
            glm::vec3 half = glm::max(0.5f * b.extent(), glm::vec3(1e-6f * b.diagonal() + 1e-12f));
            const glm::vec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
            return ellipsoid_normals(m, b.center(), axes, half * std::sqrt(3.0f));
        }
        case Abstraction::EllipsoidPca: {
            PrincipalFrame f = principal_frame(m);
            return ellipsoid_normals(m, f.center, f.axis, f.half_extent * std::sqrt(3.0f));
        }
        case Abstraction::Cylinder: {
            // Elliptic cylinder along the principal axis, cross-section from the other two.
            PrincipalFrame f = principal_frame(m);
            for (std::size_t i = 0; i < n; ++i) {
                glm::vec3 d = m.positions[i] - f.center;
                glm::vec3 g =
                    glm::dot(d, f.axis[1]) / (f.half_extent[1] * f.half_extent[1]) * f.axis[1] +
                    glm::dot(d, f.axis[2]) / (f.half_extent[2] * f.half_extent[2]) * f.axis[2];
                // On the axis: the mesh normal without its axial part; if that vanishes too (a tip
                // facing along the axis), a fixed radial direction.
                glm::vec3 nm = safe_normalize(mesh_normal(m, i), f.axis[1]);
                glm::vec3 radial = nm - glm::dot(nm, f.axis[0]) * f.axis[0];
                out[i] = safe_normalize(g, safe_normalize(radial, f.axis[1]));
            }
            return out;
        }
        case Abstraction::Sphere: {
            glm::vec3 c = m.bounds().center();
            for (std::size_t i = 0; i < n; ++i)
                out[i] = safe_normalize(m.positions[i] - c,
                                        safe_normalize(mesh_normal(m, i), {0, 0, 1}));
            return out;
        }
    }
    return out;
}

}  // namespace depict::mesh
