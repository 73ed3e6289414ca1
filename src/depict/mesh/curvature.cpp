#include "depict/mesh/curvature.h"

#include <Eigen/Dense>
#include <cmath>
#include <glm/geometric.hpp>

namespace depict::mesh {
namespace {
using glm::vec3;

// Rotate the frame (u, v) about the axis that takes its normal onto `n` (so the frame becomes
// tangent to n), without twisting it about n.
void rotate_frame(vec3 u, vec3 v, vec3 n, vec3& ru, vec3& rv) {
    const vec3 old_n = glm::cross(u, v);
    const float ndot = glm::dot(old_n, n);
    ru = u, rv = v;
    if (ndot <= -1.0f) {
        ru = -u, rv = -v;
        return;
    }
    const vec3 perp = n - ndot * old_n;
    const vec3 dperp = (old_n + n) / (1.0f + ndot);
    ru -= dperp * glm::dot(ru, perp);
    rv -= dperp * glm::dot(rv, perp);
}

// Coordinates (u1, v1), (u2, v2) of the new frame's axes in the old frame, after rotating the
// new frame into the old tangent plane.
void frame_change(vec3 ou, vec3 ov, vec3 nu, vec3 nv, float& u1, float& v1, float& u2, float& v2) {
    vec3 ru, rv;
    rotate_frame(nu, nv, glm::cross(ou, ov), ru, rv);
    u1 = glm::dot(ru, ou), v1 = glm::dot(ru, ov);
    u2 = glm::dot(rv, ou), v2 = glm::dot(rv, ov);
}

// The second fundamental form (ku, kuv, kv) given in (ou, ov), expressed in (nu, nv).
glm::vec3 project_ii(vec3 ou, vec3 ov, glm::vec3 ii, vec3 nu, vec3 nv) {
    float u1, v1, u2, v2;
    frame_change(ou, ov, nu, nv, u1, v1, u2, v2);
    return {ii.x * u1 * u1 + ii.y * (2.0f * u1 * v1) + ii.z * v1 * v1,
            ii.x * u1 * u2 + ii.y * (u1 * v2 + u2 * v1) + ii.z * v1 * v2,
            ii.x * u2 * u2 + ii.y * (2.0f * u2 * v2) + ii.z * v2 * v2};
}

// The cubic form C (C111, C112, C122, C222) given in (ou, ov), expressed in (nu, nv).
glm::vec4 project_c(vec3 ou, vec3 ov, glm::vec4 c, vec3 nu, vec3 nv) {
    float u1, v1, u2, v2;
    frame_change(ou, ov, nu, nv, u1, v1, u2, v2);
    return {c[0] * u1 * u1 * u1 + c[1] * 3.0f * u1 * u1 * v1 + c[2] * 3.0f * u1 * v1 * v1 +
                c[3] * v1 * v1 * v1,
            c[0] * u1 * u1 * u2 + c[1] * (u1 * u1 * v2 + 2.0f * u2 * u1 * v1) +
                c[2] * (u2 * v1 * v1 + 2.0f * u1 * v1 * v2) + c[3] * v1 * v1 * v2,
            c[0] * u1 * u2 * u2 + c[1] * (u2 * u2 * v1 + 2.0f * u1 * u2 * v2) +
                c[2] * (u1 * v2 * v2 + 2.0f * u2 * v1 * v2) + c[3] * v1 * v2 * v2,
            c[0] * u2 * u2 * u2 + c[1] * 3.0f * u2 * u2 * v2 + c[2] * 3.0f * u2 * v2 * v2 +
                c[3] * v2 * v2 * v2};
}

// Voronoi area of each corner of a triangle (Meyer et al. 2003, with their rule for obtuse
// triangles: half the area to the obtuse corner, a quarter to the others).
glm::vec3 corner_areas(vec3 p0, vec3 p1, vec3 p2) {
    const vec3 e[3] = {p2 - p1, p0 - p2, p1 - p0};  // e[i] opposite corner i
    const float area = 0.5f * glm::length(glm::cross(e[0], e[1]));
    if (!(area > 0.0f)) return glm::vec3(0.0f);
    const float l2[3] = {glm::dot(e[0], e[0]), glm::dot(e[1], e[1]), glm::dot(e[2], e[2])};
    // Corner i is obtuse when its opposite edge is longer than the other two together (squared).
    for (int i = 0; i < 3; ++i)
        if (l2[i] > l2[(i + 1) % 3] + l2[(i + 2) % 3]) {
            glm::vec3 w(0.25f * area);
            w[i] = 0.5f * area;
            return w;
        }
    // cot of the angle at each corner: dot/|cross| of its two edges.
    const float twice = 2.0f * area;
    const float cot0 = -glm::dot(e[1], e[2]) / twice;
    const float cot1 = -glm::dot(e[2], e[0]) / twice;
    const float cot2 = -glm::dot(e[0], e[1]) / twice;
    // Voronoi area at corner i: (|e_j|² cot_j + |e_k|² cot_k) / 8 over the edges at i.
    return {(l2[1] * cot1 + l2[2] * cot2) / 8.0f, (l2[0] * cot0 + l2[2] * cot2) / 8.0f,
            (l2[0] * cot0 + l2[1] * cot1) / 8.0f};
}

}  // namespace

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

float Curvatures::normal_curvature(std::size_t i, glm::vec3 a) const {
    const float u = glm::dot(a, dir1[i]), v = glm::dot(a, dir2[i]);
    return k1[i] * u * u + k2[i] * v * v;
}

float Curvatures::derivative(std::size_t i, glm::vec3 a, glm::vec3 b, glm::vec3 c) const {
    const float a1 = glm::dot(a, dir1[i]), a2 = glm::dot(a, dir2[i]);
    const float b1 = glm::dot(b, dir1[i]), b2 = glm::dot(b, dir2[i]);
    const float c1 = glm::dot(c, dir1[i]), c2 = glm::dot(c, dir2[i]);
    const glm::vec4 C = dcurv[i];
    // Symmetric trilinear form from its four distinct coefficients.
    return C[0] * a1 * b1 * c1 + C[1] * (a1 * b1 * c2 + a1 * b2 * c1 + a2 * b1 * c1) +
           C[2] * (a1 * b2 * c2 + a2 * b1 * c2 + a2 * b2 * c1) + C[3] * a2 * b2 * c2;
}

Curvatures estimate_curvatures(const TriangleMesh& m) {
    const std::size_t nv = m.positions.size(), nf = m.triangles.size();
    Curvatures out;
    out.k1.assign(nv, 0.0f), out.k2.assign(nv, 0.0f);
    out.dir1.assign(nv, vec3(0.0f)), out.dir2.assign(nv, vec3(0.0f));
    out.dcurv.assign(nv, glm::vec4(0.0f));
    if (m.normals.size() != nv) return out;
    const auto& P = m.positions;
    const auto& N = m.normals;

    // An initial tangent frame per vertex, from one of its edges.
    std::vector<vec3> u(nv, vec3(0.0f)), v(nv, vec3(0.0f));
    for (const auto& t : m.triangles)
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t i = t[k];
            if (u[i] != vec3(0.0f)) continue;
            vec3 e = P[t[(k + 1) % 3]] - P[i];
            vec3 d = glm::cross(e, N[i]);
            if (glm::dot(d, d) > 0.0f) u[i] = glm::normalize(d);
        }
    for (std::size_t i = 0; i < nv; ++i) {
        if (u[i] == vec3(0.0f)) {  // isolated or degenerate: any frame
            vec3 a = std::abs(N[i].x) < 0.9f ? vec3(1, 0, 0) : vec3(0, 1, 0);
            u[i] = glm::normalize(glm::cross(a, N[i]));
        }
        v[i] = glm::cross(N[i], u[i]);
    }

    std::vector<glm::vec3> corner_w(nf);
    std::vector<float> wsum(nv, 0.0f);
    for (std::size_t f = 0; f < nf; ++f) {
        const auto& t = m.triangles[f];
        corner_w[f] = corner_areas(P[t[0]], P[t[1]], P[t[2]]);
        for (int k = 0; k < 3; ++k) wsum[t[k]] += corner_w[f][k];
    }

    // Face frames and per-face fits of II, accumulated into the vertex frames.
    std::vector<vec3> fu(nf), fv(nf);
    std::vector<glm::vec3> ii(nv, glm::vec3(0.0f));  // (ku, kuv, kv) in (u, v)
    for (std::size_t f = 0; f < nf; ++f) {
        const auto& t = m.triangles[f];
        const vec3 e[3] = {P[t[2]] - P[t[1]], P[t[0]] - P[t[2]], P[t[1]] - P[t[0]]};
        const vec3 fn = glm::cross(e[0], e[1]);
        if (!(glm::dot(fn, fn) > 0.0f) || glm::dot(e[0], e[0]) <= 0.0f) {
            fu[f] = u[t[0]], fv[f] = v[t[0]];
            continue;
        }
        fu[f] = glm::normalize(e[0]);
        fv[f] = glm::normalize(glm::cross(glm::normalize(fn), fu[f]));
        Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
        Eigen::Vector3d b = Eigen::Vector3d::Zero();
        for (int j = 0; j < 3; ++j) {
            // Edge j runs from corner j+1 to j+2 (opposite corner j).
            const double eu = glm::dot(e[j], fu[f]), ev = glm::dot(e[j], fv[f]);
            const vec3 dn = N[t[(j + 2) % 3]] - N[t[(j + 1) % 3]];
            const double dnu = glm::dot(dn, fu[f]), dnv = glm::dot(dn, fv[f]);
            // [eu ev 0; 0 eu ev] (ku kuv kv)ᵀ = (dnu dnv)ᵀ
            A(0, 0) += eu * eu + 0.0, A(0, 1) += eu * ev;
            A(1, 1) += ev * ev + eu * eu, A(1, 2) += eu * ev, A(2, 2) += ev * ev;
            b(0) += dnu * eu, b(1) += dnu * ev + dnv * eu, b(2) += dnv * ev;
        }
        A(1, 0) = A(0, 1), A(2, 1) = A(1, 2);
        Eigen::Vector3d x = A.ldlt().solve(b);
        if (!x.allFinite()) continue;
        const glm::vec3 fii(static_cast<float>(x(0)), static_cast<float>(x(1)),
                            static_cast<float>(x(2)));
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t i = t[k];
            ii[i] += corner_w[f][k] * project_ii(fu[f], fv[f], fii, u[i], v[i]);
        }
    }

    // Diagonalise each vertex's tensor: principal curvatures and directions.
    for (std::size_t i = 0; i < nv; ++i) {
        if (wsum[i] > 0.0f) ii[i] /= wsum[i];
        const float ku = ii[i].x, kuv = ii[i].y, kv = ii[i].z;
        float c = 1.0f, s = 0.0f, tt = 0.0f;
        if (kuv != 0.0f) {  // one Jacobi rotation
            const float h = 0.5f * (kv - ku) / kuv;
            tt = h < 0.0f ? 1.0f / (h - std::sqrt(1.0f + h * h))
                          : 1.0f / (h + std::sqrt(1.0f + h * h));
            c = 1.0f / std::sqrt(1.0f + tt * tt);
            s = tt * c;
        }
        float k1 = ku - tt * kuv, k2 = kv + tt * kuv;
        vec3 d1;
        if (std::abs(k1) >= std::abs(k2)) {
            d1 = c * u[i] - s * v[i];
        } else {
            std::swap(k1, k2);
            d1 = s * u[i] + c * v[i];
        }
        out.k1[i] = k1, out.k2[i] = k2;
        out.dir1[i] = glm::normalize(d1);
        out.dir2[i] = glm::cross(N[i], out.dir1[i]);
    }

    // Per-face fits of the derivative tensor to the differences of the vertices' II along the
    // edges, accumulated into the principal frames.
    for (std::size_t f = 0; f < nf; ++f) {
        const auto& t = m.triangles[f];
        const vec3 e[3] = {P[t[2]] - P[t[1]], P[t[0]] - P[t[2]], P[t[1]] - P[t[0]]};
        if (!(glm::dot(glm::cross(e[0], e[1]), glm::cross(e[0], e[1])) > 0.0f)) continue;
        glm::vec3 fii[3];
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t i = t[k];
            fii[k] =
                project_ii(out.dir1[i], out.dir2[i], {out.k1[i], 0.0f, out.k2[i]}, fu[f], fv[f]);
        }
        Eigen::Matrix4d A = Eigen::Matrix4d::Zero();
        Eigen::Vector4d b = Eigen::Vector4d::Zero();
        for (int j = 0; j < 3; ++j) {
            const double eu = glm::dot(e[j], fu[f]), ev = glm::dot(e[j], fv[f]);
            const glm::vec3 d = fii[(j + 2) % 3] - fii[(j + 1) % 3];
            // [eu ev 0 0; 0 eu ev 0; 0 0 eu ev] (C0 C1 C2 C3)ᵀ = (dku dkuv dkv)ᵀ
            const double rows[3][4] = {{eu, ev, 0, 0}, {0, eu, ev, 0}, {0, 0, eu, ev}};
            const double rhs[3] = {d.x, d.y, d.z};
            for (int r = 0; r < 3; ++r)
                for (int a = 0; a < 4; ++a) {
                    b(a) += rows[r][a] * rhs[r];
                    for (int c = 0; c < 4; ++c) A(a, c) += rows[r][a] * rows[r][c];
                }
        }
        Eigen::Vector4d x = A.ldlt().solve(b);
        if (!x.allFinite()) continue;
        const glm::vec4 fc(static_cast<float>(x(0)), static_cast<float>(x(1)),
                           static_cast<float>(x(2)), static_cast<float>(x(3)));
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t i = t[k];
            out.dcurv[i] += corner_w[f][k] * project_c(fu[f], fv[f], fc, out.dir1[i], out.dir2[i]);
        }
    }
    for (std::size_t i = 0; i < nv; ++i)
        if (wsum[i] > 0.0f) out.dcurv[i] /= wsum[i];
    return out;
}

}  // namespace depict::mesh
