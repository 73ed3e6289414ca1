#include "depict/render/patterns/pattern_frame.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <map>
#include <tuple>

#include "depict/core/check.h"

namespace depict::render {
namespace {

std::complex<double> cx(glm::dvec2 v) { return {v.x, v.y}; }
glm::dvec2 vec(std::complex<double> c) { return {c.real(), c.imag()}; }

}  // namespace

glm::dvec2 Similarity::apply(glm::dvec2 p) const { return to + vec(z * cx(p - from)); }

Similarity Similarity::inverse() const {
    Similarity s;
    s.from = to;
    s.to = from;
    s.z = 1.0 / z;
    return s;
}

Similarity fit_similarity(const std::vector<glm::dvec2>& prev, const std::vector<glm::dvec2>& cur,
                          const std::vector<double>* weights, bool symmetric) {
    DEPICT_CHECK(prev.size() == cur.size());
    DEPICT_CHECK(weights == nullptr || weights->size() == prev.size());
    Similarity s;
    const std::size_t n = prev.size();
    if (n == 0) return s;
    double wsum = 0;
    glm::dvec2 pb(0.0), cb(0.0);
    for (std::size_t i = 0; i < n; ++i) {
        const double w = weights ? (*weights)[i] : 1.0;
        wsum += w;
        pb += w * prev[i];
        cb += w * cur[i];
    }
    if (!(wsum > 0)) return s;
    pb /= wsum;
    cb /= wsum;
    s.from = pb;
    s.to = cb;
    double dot = 0, cross = 0, pp = 0, cc = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const double w = weights ? (*weights)[i] : 1.0;
        const glm::dvec2 p = prev[i] - pb, c = cur[i] - cb;
        dot += w * (p.x * c.x + p.y * c.y);
        cross += w * (p.x * c.y - p.y * c.x);
        pp += w * glm::dot(p, p);
        cc += w * glm::dot(c, c);
    }
    if (!(pp > 0) || !(cc > 0)) return s;  // one point (or all coincide): a translation
    s.z = std::complex<double>(dot, cross) / pp;
    if (symmetric && std::abs(s.z) > 0) s.z *= std::sqrt(cc / pp) / std::abs(s.z);
    return s;
}

void PatternFrame::update(const Similarity& s) {
    o = s.apply(o);
    u = vec(s.z * cx(u));
    v = vec(s.z * cx(v));
    scale *= s.scale();
}

glm::dvec2 PatternFrame::uv(glm::dvec2 q) const {
    const glm::dvec2 d = q - o;
    return {glm::dot(d, u) / glm::dot(u, u), glm::dot(d, v) / glm::dot(v, v)};
}

LodBlend lod_blend(double cumulative_scale, double s0, double s1) {
    LodBlend b;
    if (!(cumulative_scale > 0) || !std::isfinite(cumulative_scale)) return b;
    // s = 2^k · folded, folded in [1, 2).
    int k = 0;
    double f = std::frexp(cumulative_scale, &k) * 2.0;  // frexp gives [0.5, 1)
    if (f >= 2.0) f /= 2.0;
    b.folded = f;
    b.t = f <= s0 ? 0.0 : f >= s1 ? 1.0 : (f - s0) / (s1 - s0);
    return b;
}

std::vector<SurfaceSample> stratified_samples(const mesh::TriangleMesh& m, float cell, Rng& rng) {
    DEPICT_CHECK(cell > 0);
    std::vector<SurfaceSample> out;
    // Candidates per triangle ∝ its area: 8 per cell face on average.
    std::map<std::tuple<int, int, int>, std::size_t> kept;
    const double per_area = 8.0 / (static_cast<double>(cell) * cell);
    for (std::size_t t = 0; t < m.triangles.size(); ++t) {
        const auto& tri = m.triangles[t];
        const glm::vec3 a = m.positions[tri.x], b = m.positions[tri.y], c = m.positions[tri.z];
        const double area = 0.5 * glm::length(glm::cross(b - a, c - a));
        double expect = area * per_area;
        int count = static_cast<int>(expect);
        if (rng.uniform() < expect - count) ++count;
        for (int k = 0; k < count; ++k) {
            double r1 = rng.uniform(), r2 = rng.uniform();
            if (r1 + r2 > 1) {
                r1 = 1 - r1;
                r2 = 1 - r2;
            }
            const glm::vec3 p =
                a + static_cast<float>(r1) * (b - a) + static_cast<float>(r2) * (c - a);
            const auto key = std::make_tuple(static_cast<int>(std::floor(p.x / cell)),
                                             static_cast<int>(std::floor(p.y / cell)),
                                             static_cast<int>(std::floor(p.z / cell)));
            if (kept.count(key)) continue;  // one sample per cell: the first candidate
            SurfaceSample s;
            s.position = p;
            const glm::vec3 na = m.normals.empty() ? glm::vec3(0) : m.normals[tri.x];
            const glm::vec3 nb = m.normals.empty() ? glm::vec3(0) : m.normals[tri.y];
            const glm::vec3 nc = m.normals.empty() ? glm::vec3(0) : m.normals[tri.z];
            glm::vec3 n = (1.0f - static_cast<float>(r1 + r2)) * na + static_cast<float>(r1) * nb +
                          static_cast<float>(r2) * nc;
            if (glm::length(n) < 1e-6f) n = glm::cross(b - a, c - a);
            s.normal = glm::normalize(n);
            s.object = m.vertex_object.empty() ? 0u : m.vertex_object[tri.x];
            kept.emplace(key, out.size());
            out.push_back(s);
        }
    }
    return out;
}

float sample_cell_for(const mesh::TriangleMesh& m, int target) {
    double area = 0;
    for (const auto& tri : m.triangles)
        area += 0.5 * glm::length(glm::cross(m.positions[tri.y] - m.positions[tri.x],
                                             m.positions[tri.z] - m.positions[tri.x]));
    return static_cast<float>(std::sqrt(area / std::max(1, target)));
}

Projected project(const SurfaceSample& s, const scene::Camera& cam, int width, int height) {
    const float aspect = static_cast<float>(width) / static_cast<float>(height);
    return project(s, cam, cam.projection(aspect) * cam.view(), width, height);
}

Projected project(const SurfaceSample& s, const scene::Camera& cam, const glm::mat4& view_proj,
                  int width, int height) {
    Projected p;
    const glm::vec4 clip = view_proj * glm::vec4(s.position, 1.0f);
    p.front = glm::dot(s.normal, cam.toward_viewer(s.position)) > 0.0f;
    p.before_near = (cam.orthographic ? cam.depth(s.position) : clip.w) > cam.near_plane;
    if (clip.w <= 0) return p;
    const glm::dvec3 ndc = glm::dvec3(clip) / static_cast<double>(clip.w);
    p.pixel = glm::dvec2((ndc.x * 0.5 + 0.5) * width, (0.5 - ndc.y * 0.5) * height);
    p.in_frustum = std::abs(ndc.x) <= 1 && std::abs(ndc.y) <= 1 && ndc.z >= -1 && ndc.z <= 1;
    return p;
}

SampleMatch match_samples(const std::vector<SurfaceSample>& samples, std::uint32_t object,
                          const scene::Camera& prev, const scene::Camera& cur, int width,
                          int height, double relax, const glm::mat4& prev_model,
                          const glm::mat4& cur_model, SampleWeights weights) {
    SampleMatch m;
    const float aspect = static_cast<float>(width) / static_cast<float>(height);
    const glm::mat4 mp = prev.projection(aspect) * prev.view(),
                    mc = cur.projection(aspect) * cur.view();
    const glm::mat4 identity(1.0f);
    const bool moving = prev_model != identity || cur_model != identity;
    auto placed = [moving](const SurfaceSample& s, const glm::mat4& model) {
        if (!moving) return s;
        SurfaceSample o = s;
        o.position = glm::vec3(model * glm::vec4(s.position, 1.0f));
        o.normal = glm::mat3(model) * s.normal;  // rigid or uniformly scaled: the sign suffices
        return o;
    };
    // n·v (or n·v / distance², what a sample's area shrinks by in the picture: n·v alone in an
    // orthographic view) of a placed sample seen by `cam`.
    auto weight = [weights](const SurfaceSample& q, const scene::Camera& cam) {
        const glm::vec3 to_eye = cam.eye - q.position;
        const float d2 = cam.orthographic ? 1.0f : glm::dot(to_eye, to_eye);
        const float facing =
            std::max(0.0f, glm::dot(glm::normalize(q.normal), cam.toward_viewer(q.position)));
        return static_cast<double>(weights == SampleWeights::Facing ? facing : facing / d2);
    };
    const double mx = 0.5 * (relax - 1.0) * width, my = 0.5 * (relax - 1.0) * height;
    auto inside = [&](const Projected& q) {
        return q.before_near && q.pixel.x >= -mx && q.pixel.x <= width + mx && q.pixel.y >= -my &&
               q.pixel.y <= height + my;
    };
    for (const auto& smp : samples) {
        if (smp.object != object) continue;
        const SurfaceSample sp = placed(smp, prev_model), sc = placed(smp, cur_model);
        const Projected p = project(sp, prev, mp, width, height);
        const Projected c = project(sc, cur, mc, width, height);
        // Only samples facing the camera in both frames: a back-facing one is hidden and its
        // motion is not what the picture shows. The relaxed set (for an object mostly out of
        // view) widens the frustum only.
        if (!(p.front && c.front)) continue;
        const bool strict = p.in_frustum && c.in_frustum;
        for (SamplePairs* set :
             {strict ? &m.strict : nullptr, inside(p) && inside(c) ? &m.relaxed : nullptr}) {
            if (!set) continue;
            set->prev.push_back(p.pixel);
            set->cur.push_back(c.pixel);
            // The mean over the two frames.
            if (weights != SampleWeights::None)
                set->weight.push_back(0.5 * (weight(sp, prev) + weight(sc, cur)));
        }
    }
    return m;
}

Similarity fit_object(const SampleMatch& m, int* used, int min_samples) {
    const SamplePairs& pairs =
        static_cast<int>(m.strict.prev.size()) >= min_samples ? m.strict : m.relaxed;
    if (used) *used = static_cast<int>(pairs.prev.size());
    if (pairs.prev.empty()) return Similarity{};
    return fit_similarity(pairs.prev, pairs.cur, pairs.weight.empty() ? nullptr : &pairs.weight);
}

Sliding sliding_of(const SamplePairs& visible, const Similarity& s) {
    Sliding out;
    std::vector<double> d;
    for (std::size_t i = 0; i < visible.prev.size(); ++i)
        d.push_back(glm::length(s.apply(visible.prev[i]) - visible.cur[i]));
    out.samples = static_cast<int>(d.size());
    if (d.empty()) return out;
    std::sort(d.begin(), d.end());
    double sum = 0;
    for (double x : d) sum += x;
    out.mean = sum / static_cast<double>(d.size());
    out.median = d[d.size() / 2];
    out.p95 =
        d[std::min(d.size() - 1, static_cast<std::size_t>(0.95 * static_cast<double>(d.size())))];
    return out;
}

Similarity object_similarity(const std::vector<SurfaceSample>& samples, std::uint32_t object,
                             const scene::Camera& prev, const scene::Camera& cur, int width,
                             int height, int* used, int min_samples, double relax) {
    return fit_object(match_samples(samples, object, prev, cur, width, height, relax), used,
                      min_samples);
}

Sliding measure_sliding(const std::vector<SurfaceSample>& samples, std::uint32_t object,
                        const scene::Camera& prev, const scene::Camera& cur, int width, int height,
                        const Similarity& s) {
    return sliding_of(match_samples(samples, object, prev, cur, width, height).strict, s);
}

}  // namespace depict::render
