#include "depict/mesh/particles.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/geometric.hpp>

#include "depict/core/check.h"
#include "depict/core/error.h"
#include "depict/core/parallel.h"

namespace depict::mesh {
namespace {

std::uint64_t splitmix(std::uint64_t x) {
    x += 0x9e3779b97f4a7c15ull;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
    return x ^ (x >> 31);
}

//! Two uniform numbers in [0, 1) from a hash.
glm::vec2 unit2(std::uint64_t h) {
    return glm::vec2(static_cast<float>(h & 0xffffffu) / 16777216.0f,
                     static_cast<float>((h >> 24) & 0xffffffu) / 16777216.0f);
}

//! The centroid moved toward the corners by up to `jitter` (a point of the triangle).
glm::vec3 jittered_centroid(std::uint64_t h, float jitter) {
    const glm::vec2 r = unit2(h) * 2.0f - 1.0f;
    glm::vec3 b(1.0f / 3.0f);
    b.x += jitter * r.x / 3.0f;
    b.y += jitter * r.y / 3.0f;
    b.z = 1.0f - b.x - b.y;
    return b;
}

constexpr int kMaxSubdivision = 12;

//! A node's refinement factor in [½, 1], log-uniform, from a hash.
float threshold_factor(std::uint64_t h) {
    return std::exp2(-static_cast<float>(h & 0xffffffu) / 16777216.0f);
}
constexpr int kMaxOctreeLevel = 48;

}  // namespace

ParticleTree::ParticleTree(const TriangleMesh& mesh, std::uint64_t seed, float jitter, int object)
    : jitter_(jitter), seed_(seed) {
    // The object's triangles only, each with its corners and normals (so the trees of a mesh
    // of many objects cost what their objects do), numbered locally; ids keep the mesh's.
    const bool normals = mesh.normals.size() == mesh.positions.size();
    for (std::uint32_t t = 0; t < mesh.triangles.size(); ++t) {
        const glm::uvec3 tri = mesh.triangles[t];
        const std::uint32_t obj = tri.x < mesh.vertex_object.size() ? mesh.vertex_object[tri.x] : 0;
        if (object >= 0 && obj != static_cast<std::uint32_t>(object)) continue;
        global_.push_back(t);
        tri_object_.push_back(obj);
        for (unsigned k = 0; k < 3; ++k) {
            positions_.push_back(mesh.positions[tri[static_cast<int>(k)]]);
            normals_.push_back(normals ? mesh.normals[tri[static_cast<int>(k)]] : glm::vec3(0.0f));
        }
    }
    if (global_.empty()) throw InputError("painterly: no triangles to place particles on");
    const auto n = static_cast<std::uint32_t>(global_.size());
    particles_.resize(n);
    std::vector<std::uint32_t> items(n);
    for (std::uint32_t i = 0; i < n; ++i) {
        const std::uint64_t id = static_cast<std::uint64_t>(global_[i]) + 1;
        particles_[i] = at(i, jittered_centroid(splitmix(seed ^ splitmix(id)), jitter), id);
        items[i] = i;
    }
    glm::vec3 lo = particles_[items[0]].position, hi = lo;
    for (std::uint32_t t : items) {
        lo = glm::min(lo, particles_[t].position);
        hi = glm::max(hi, particles_[t].position);
    }
    // A cube around the particles, so cells stay cubes.
    const glm::vec3 c = 0.5f * (lo + hi);
    const float h = 0.5f * std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z, 1e-6f}) * 1.001f;
    nodes_.reserve(2 * items.size());
    nodes_.emplace_back();
    build(0, items, 0, items.size(), c - glm::vec3(h), c + glm::vec3(h), 1);
    // Each node's particle beside it in memory, so the cut reads both in order.
    node_particles_.reserve(nodes_.size());
    for (const Node& nd : nodes_) node_particles_.push_back(particles_[nd.particle]);
    std::vector<Anchor>().swap(particles_);  // only the build needs them by triangle
    cut_nodes_.reserve(nodes_.size());
    for (const Node& nd : nodes_) {
        CutNode cn;
        cn.centre = 0.5f * (nd.lo + nd.hi);
        cn.radius = 0.5f * glm::length(nd.hi - nd.lo);
        cn.first_child = nd.first_child;
        cn.child_count = nd.child_count;
        cn.parents_particle = nd.parents_particle;
        cn.threshold = nd.threshold;
        cn.particle = nd.particle;
        cut_nodes_.push_back(cn);
    }
    std::vector<Node>().swap(nodes_);
}

void ParticleTree::refit(const std::vector<glm::uvec3>& triangles,
                         const std::vector<glm::vec3>& positions,
                         const std::vector<glm::vec3>& normals) {
    const bool with_normals = normals.size() == positions.size();
    for (std::size_t i = 0; i < global_.size(); ++i) {
        if (global_[i] >= triangles.size())
            throw InternalError("ParticleTree::refit: a triangle lost");
        const glm::uvec3 tri = triangles[global_[i]];
        for (int k = 0; k < 3; ++k) {
            if (tri[k] >= positions.size())
                throw InternalError("ParticleTree::refit: a vertex lost");
            positions_[3 * i + static_cast<std::size_t>(k)] = positions[tri[k]];
            normals_[3 * i + static_cast<std::size_t>(k)] =
                with_normals ? normals[tri[k]] : glm::vec3(0.0f);
        }
    }
    // Children come after their parents: boxes from the leaves up.
    std::vector<glm::vec3> lo(cut_nodes_.size()), hi(cut_nodes_.size());
    for (std::size_t n = cut_nodes_.size(); n-- > 0;) {
        CutNode& cn = cut_nodes_[n];
        const std::uint64_t id = node_particles_[n].id;
        node_particles_[n] =
            at(cn.particle, jittered_centroid(splitmix(seed_ ^ splitmix(id)), jitter_), id);
        if (cn.child_count == 0) {
            const glm::vec3* p = &positions_[3 * static_cast<std::size_t>(cn.particle)];
            for (int k = 0; k < 3; ++k)
                corners_[cn.first_child + static_cast<std::uint32_t>(k)] = p[k];
            lo[n] = glm::min(p[0], glm::min(p[1], p[2]));
            hi[n] = glm::max(p[0], glm::max(p[1], p[2]));
        } else {
            lo[n] = glm::vec3(INFINITY);
            hi[n] = glm::vec3(-INFINITY);
            for (std::uint32_t c = cn.first_child; c < cn.first_child + cn.child_count; ++c)
                lo[n] = glm::min(lo[n], lo[c]), hi[n] = glm::max(hi[n], hi[c]);
        }
        cn.centre = 0.5f * (lo[n] + hi[n]);
        cn.radius = 0.5f * glm::length(hi[n] - lo[n]);
    }
}

Anchor ParticleTree::at(std::uint32_t tri, glm::vec3 b, std::uint64_t id) const {
    const glm::vec3* p = &positions_[3 * static_cast<std::size_t>(tri)];
    const glm::vec3* nv = &normals_[3 * static_cast<std::size_t>(tri)];
    Anchor a;
    a.id = id;
    a.object = tri_object_[tri];
    a.position = b.x * p[0] + b.y * p[1] + b.z * p[2];
    glm::vec3 n = b.x * nv[0] + b.y * nv[1] + b.z * nv[2];
    if (glm::length(n) < 1e-12f) n = glm::cross(p[1] - p[0], p[2] - p[0]);
    const float len = glm::length(n);
    a.normal = len > 0.0f ? n / len : glm::vec3(0.0f, 0.0f, 1.0f);
    return a;
}

void ParticleTree::build(std::uint32_t node, std::vector<std::uint32_t>& items, std::size_t begin,
                         std::size_t end, glm::vec3 cell_lo, glm::vec3 cell_hi, int level) {
    depth_ = std::max(depth_, level);
    const std::size_t n = end - begin;
    if (n == 1) {
        const std::uint32_t t = items[begin];
        const glm::vec3* p = &positions_[3 * static_cast<std::size_t>(t)];
        Node& leaf = nodes_[node];
        leaf.particle = t;
        leaf.threshold = threshold_factor(splitmix(0x5eed0000ull + node));
        leaf.lo = glm::min(p[0], glm::min(p[1], p[2]));
        leaf.hi = glm::max(p[0], glm::max(p[1], p[2]));
        // Its corners, stored in the order the cut visits leaves (for cache-friendly reads).
        leaf.first_child = static_cast<std::uint32_t>(corners_.size());
        corners_.insert(corners_.end(), {p[0], p[1], p[2]});
        return;
    }
    const glm::vec3 mid = 0.5f * (cell_lo + cell_hi);
    // The octants (or, for particles that coincide past the deepest level, one leaf each).
    std::array<std::size_t, 9> bounds{};
    std::vector<std::pair<glm::vec3, glm::vec3>> cells;
    std::vector<std::pair<std::size_t, std::size_t>> ranges;
    if (level >= kMaxOctreeLevel) {
        for (std::size_t i = begin; i < end; ++i) {
            ranges.emplace_back(i, i + 1);
            cells.emplace_back(cell_lo, cell_hi);
        }
    } else {
        auto octant = [&](std::uint32_t t) {
            const glm::vec3 p = particles_[t].position;
            return (p.x >= mid.x ? 1 : 0) + (p.y >= mid.y ? 2 : 0) + (p.z >= mid.z ? 4 : 0);
        };
        std::stable_sort(items.begin() + static_cast<std::ptrdiff_t>(begin),
                         items.begin() + static_cast<std::ptrdiff_t>(end),
                         [&](std::uint32_t a, std::uint32_t b) { return octant(a) < octant(b); });
        std::size_t i = begin;
        for (int o = 0; o < 8; ++o) {
            const std::size_t start = i;
            while (i < end && octant(items[i]) == o) ++i;
            bounds[static_cast<std::size_t>(o)] = start;
            if (i == start) continue;
            glm::vec3 lo = cell_lo, hi = cell_hi;
            for (int a = 0; a < 3; ++a) {
                if (o & (1 << a))
                    lo[a] = mid[a];
                else
                    hi[a] = mid[a];
            }
            ranges.emplace_back(start, i);
            cells.emplace_back(lo, hi);
        }
    }
    DEPICT_CHECK(ranges.size() <= 0xffff);  // the coinciding particles of one deepest cell
    const auto first = static_cast<std::uint32_t>(nodes_.size());
    nodes_.resize(nodes_.size() + ranges.size());
    nodes_[node].first_child = first;
    nodes_[node].child_count = static_cast<std::uint16_t>(ranges.size());
    for (std::size_t c = 0; c < ranges.size(); ++c)
        build(first + static_cast<std::uint32_t>(c), items, ranges[c].first, ranges[c].second,
              cells[c].first, cells[c].second, level + 1);
    // The child particle closest to the cell's centre; the box of the whole subtree.
    Node& me = nodes_[node];
    me.threshold = threshold_factor(splitmix(0x5eed0000ull + node));
    float best = INFINITY;
    me.lo = glm::vec3(INFINITY);
    me.hi = glm::vec3(-INFINITY);
    for (std::uint32_t c = first; c < first + me.child_count; ++c) {
        const Node& ch = nodes_[c];
        const float d = glm::length(particles_[ch.particle].position - mid);
        if (d < best) {
            best = d;
            me.particle = ch.particle;
        }
        me.lo = glm::min(me.lo, ch.lo);
        me.hi = glm::max(me.hi, ch.hi);
    }
    for (std::uint32_t c = first; c < first + me.child_count; ++c)
        nodes_[c].parents_particle = nodes_[c].particle == me.particle ? 1 : 0;
}

//! What the cut needs of the camera.
struct ParticleTree::View {
    glm::mat4 vp;
    float focal_px, half_w, half_h, margin, min_size;
    bool orthographic;   //!< clip w is 1 everywhere: sizes do not shrink with depth
    std::size_t budget;  //!< the most anchors one share of the tree may add
};

namespace {

//! The projection of a sphere (centre, radius) for the cut: its diameter in pixels at its
//! centre's depth, and whether it is worth refining (in front of the eye and on screen).
struct SphereView {
    float diameter = 0.0f;
    bool visible = false;
};

SphereView view_sphere(const glm::mat4& vp, float focal_px, float half_w, float half_h,
                       float margin, bool orthographic, glm::vec3 c, float r) {
    SphereView v;
    const glm::vec4 clip = vp * glm::vec4(c, 1.0f);
    if (!orthographic) {  // (orthographic: no eye to be behind or inside; clip.w is 1)
        if (clip.w + r <= 1e-6f) return v;  // wholly behind the eye
        if (clip.w <= r) {                  // the eye is in (or at) the sphere: refine
            v.diameter = INFINITY;
            v.visible = true;
            return v;
        }
    }
    v.diameter = 2.0f * r * focal_px / clip.w;
    const float x = clip.x / clip.w * half_w, y = clip.y / clip.w * half_h;
    const float reach = 0.5f * v.diameter + margin;
    v.visible = std::abs(x) <= half_w + reach && std::abs(y) <= half_h + reach;
    return v;
}

//! A triangle's projection for the cut: its longest edge in pixels (every point of it is that
//! close to a particle inside it), exact where the box's sphere over-estimates foreshortened
//! and elongated triangles.
SphereView view_triangle(const glm::mat4& vp, float half_w, float half_h, float margin,
                         const glm::vec3* p) {
    SphereView v;
    glm::vec2 q[3];
    int behind = 0;
    for (int i = 0; i < 3; ++i) {
        const glm::vec4 c = vp * glm::vec4(p[i], 1.0f);
        if (c.w <= 1e-6f) {
            ++behind;
            continue;
        }
        q[i] = glm::vec2(c.x / c.w * half_w, c.y / c.w * half_h);
    }
    if (behind == 3) return v;
    if (behind > 0) {  // crossing the eye's plane: refine
        v.diameter = INFINITY;
        v.visible = true;
        return v;
    }
    v.diameter =
        std::max({glm::length(q[0] - q[1]), glm::length(q[1] - q[2]), glm::length(q[2] - q[0])});
    const glm::vec2 lo = glm::min(q[0], glm::min(q[1], q[2])),
                    hi = glm::max(q[0], glm::max(q[1], q[2]));
    v.visible = hi.x >= -half_w - margin && lo.x <= half_w + margin && hi.y >= -half_h - margin &&
                lo.y <= half_h + margin;
    return v;
}

}  // namespace

void ParticleTree::visit(const View& v, std::uint32_t id, std::vector<Anchor>& out,
                         std::vector<std::uint32_t>& pending, SelectionStats& st) const {
    const CutNode& nd = cut_nodes_[id];
    ++st.visited;
    if (out.size() >= v.budget) {
        st.truncated = true;
        return;
    }
    if (!nd.parents_particle) {
        const Anchor& a = node_particles_[id];
        if ((v.vp * glm::vec4(a.position, 1.0f)).w > 0.0f) out.push_back(a);
    }
    const SphereView sv =
        nd.child_count == 0
            ? view_triangle(v.vp, v.half_w, v.half_h, v.margin, &corners_[nd.first_child])
            : view_sphere(v.vp, v.focal_px, v.half_w, v.half_h, v.margin, v.orthographic, nd.centre,
                          nd.radius);
    if (!sv.visible || !(sv.diameter > v.min_size * nd.threshold)) return;
    if (nd.child_count > 0) {
        for (std::uint32_t c = nd.first_child + nd.child_count; c-- > nd.first_child;)
            pending.push_back(c);
    } else {
        // A single triangle still too large for one stroke: subdivided at run time.
        const glm::vec3 corners[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
        subdivide(v, nd.particle, corners, 1, 0, out, st);
    }
}

void ParticleTree::select(const glm::mat4& vp, int width, int height, float min_size,
                          std::vector<Anchor>& out, SelectionStats* stats, float margin,
                          std::size_t max_anchors) const {
    DEPICT_CHECK(min_size > 0.0f);
    out.clear();
    View v;
    v.vp = vp;
    v.half_w = 0.5f * static_cast<float>(width);
    v.half_h = 0.5f * static_cast<float>(height);
    // |row 1 of P·V| = P[1][1] for a rigid view: the focal length in half-heights.
    // (Orthographic: pixels per world unit, the same at every depth.)
    v.focal_px = glm::length(glm::vec3(vp[0][1], vp[1][1], vp[2][1])) * v.half_h;
    v.orthographic = vp[0][3] == 0.0f && vp[1][3] == 0.0f && vp[2][3] == 0.0f;
    v.margin = margin;
    v.min_size = min_size;
    v.budget = max_anchors;
    // The cut keeps a node by a test of its own (its projected size against its threshold), so
    // the nodes kept do not depend on the order of the visit: the top of the tree level by
    // level until there are enough subtrees to share, then each subtree depth first (the order
    // the nodes are stored in), in parallel, the pieces joined in order — the same anchors,
    // in the same order, whatever the number of threads.
    SelectionStats st;
    std::vector<std::uint32_t> level = {0u}, next, kids;
    while (!level.empty() && level.size() < 256) {
        next.clear();
        for (std::uint32_t id : level) {
            kids.clear();
            visit(v, id, out, kids, st);
            next.insert(next.end(), kids.rbegin(), kids.rend());
        }
        std::swap(level, next);
    }
    std::vector<std::vector<Anchor>> pieces(level.size());
    std::vector<SelectionStats> piece_stats(level.size());
    View share = v;  // each subtree its part of what the top of the tree left
    share.budget = level.empty()
                       ? 0
                       : (max_anchors > out.size() ? max_anchors - out.size() : 0) / level.size();
    parallel_for(0, level.size(), [&](std::size_t i) {
        std::vector<std::uint32_t> stack = {level[i]};
        while (!stack.empty()) {
            const std::uint32_t id = stack.back();
            stack.pop_back();
            visit(share, id, pieces[i], stack, piece_stats[i]);
        }
    });
    for (std::size_t i = 0; i < pieces.size(); ++i) {
        out.insert(out.end(), pieces[i].begin(), pieces[i].end());
        st.visited += piece_stats[i].visited;
        st.subdivided += piece_stats[i].subdivided;
        st.truncated = st.truncated || piece_stats[i].truncated;
    }
    st.selected = out.size();
    if (stats) *stats = st;
}

void ParticleTree::subdivide(const View& v, std::uint32_t tri, const glm::vec3 bary[3],
                             std::uint64_t path, int level, std::vector<Anchor>& out,
                             SelectionStats& st) const {
    if (level >= kMaxSubdivision) return;
    if (out.size() >= v.budget) {
        st.truncated = true;
        return;
    }
    ++st.subdivided;
    const glm::vec3 m01 = 0.5f * (bary[0] + bary[1]), m12 = 0.5f * (bary[1] + bary[2]),
                    m20 = 0.5f * (bary[2] + bary[0]);
    const glm::vec3 kids[4][3] = {
        {bary[0], m01, m20}, {m01, bary[1], m12}, {m20, m12, bary[2]}, {m01, m12, m20}};
    const glm::vec3* corner = &positions_[3 * static_cast<std::size_t>(tri)];
    const std::uint64_t global = global_[tri];
    auto world = [&](glm::vec3 b) { return b.x * corner[0] + b.y * corner[1] + b.z * corner[2]; };
    for (int k = 0; k < 4; ++k) {
        const std::uint64_t child = path * 4 + static_cast<std::uint64_t>(k);
        // The middle child keeps its parent's particle (the same centroid); the others get one.
        if (k < 3) {
            const glm::vec3 j = jittered_centroid(splitmix(child ^ (global << 20)), jitter_);
            const glm::vec3 b = j.x * kids[k][0] + j.y * kids[k][1] + j.z * kids[k][2];
            const Anchor a = at(tri, b, (global + 1) | (child << 32));
            if (out.size() >= v.budget) {
                st.truncated = true;
                return;
            }
            if ((v.vp * glm::vec4(a.position, 1.0f)).w > 0.0f) out.push_back(a);
        }
        const glm::vec3 p[3] = {world(kids[k][0]), world(kids[k][1]), world(kids[k][2])};
        const SphereView sv = view_triangle(v.vp, v.half_w, v.half_h, v.margin, p);
        const float f = threshold_factor(splitmix(child * 0x9e3779b97f4a7c15ull + global));
        if (sv.visible && sv.diameter > v.min_size * f)
            subdivide(v, tri, kids[k], child, level + 1, out, st);
    }
}

}  // namespace depict::mesh
