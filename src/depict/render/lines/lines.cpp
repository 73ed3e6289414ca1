#include "depict/render/lines/lines.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <limits>
#include <sstream>
#include <unordered_map>

#include "depict/core/error.h"
#include "depict/core/parallel.h"

namespace depict::render::lines {
namespace {
using glm::vec2;
using glm::vec3;
using glm::vec4;

constexpr float kInf = std::numeric_limits<float>::infinity();

std::uint64_t edge_key(std::uint32_t a, std::uint32_t b) {
    if (a > b) std::swap(a, b);
    return (static_cast<std::uint64_t>(a) << 32) | b;
}

// Chain-end keys: a crossing on a mesh edge or a mesh vertex, tagged with the line kind so
// lines of different kinds never join.
std::uint64_t crossing_key(std::uint64_t edge, int kind) {
    return (edge * 8u + static_cast<std::uint64_t>(kind)) * 2u;
}
std::uint64_t vertex_key(std::uint32_t v, int kind) {
    return ((static_cast<std::uint64_t>(v) * 8u + static_cast<std::uint64_t>(kind)) * 2u) + 1u;
}

drawing::Nature nature_of(int kind) {
    switch (kind) {
        case 0:
            return drawing::Nature::Silhouette;
        case 1:
            return drawing::Nature::Crease;
        case 2:
            return drawing::Nature::Border;
        default:
            return drawing::Nature::Suggestive;
    }
}

struct Segment {
    std::uint64_t ka, kb;
    vec3 a, b;
    int kind;  // 0 silhouette, 1 crease, 2 border, 3 suggestive
    std::uint32_t object;
};

// How many segments share a chain-end key, and the first two of them.
struct Touch {
    std::uint32_t n = 0, s0 = 0, s1 = 0;
    std::size_t size() const { return n; }
};

// World → pixel projection with linear depth (the clip w).
struct Projector {
    glm::mat4 vp, view;
    float width, height, near_plane;
    bool orthographic;  // depth is then affine in screen space, not its inverse
    Projector(const scene::Camera& cam, int w, int h)
        : vp(cam.projection(static_cast<float>(w) / static_cast<float>(h)) * cam.view()),
          view(cam.view()),
          width(static_cast<float>(w)),
          height(static_cast<float>(h)),
          near_plane(cam.near_plane),
          orthographic(cam.orthographic) {}
    // x, y in pixels (y down), z = depth along the focal axis (clip w in perspective).
    vec3 operator()(vec3 p) const {
        vec4 c = vp * vec4(p, 1.0f);
        const float z = orthographic ? -(view * vec4(p, 1.0f)).z : c.w;
        if (!(z > near_plane)) return vec3(0.0f, 0.0f, -1.0f);
        return {(c.x / c.w * 0.5f + 0.5f) * width, (0.5f - c.y / c.w * 0.5f) * height, z};
    }
};

}  // namespace

unsigned parse_kinds(const std::string& list) {
    unsigned k = 0;
    std::stringstream ss(list);
    std::string item;
    while (std::getline(ss, item, ',')) {
        if (item == "silhouette" || item == "silhouettes")
            k |= kSilhouette;
        else if (item == "crease" || item == "creases")
            k |= kCrease;
        else if (item == "border" || item == "borders")
            k |= kBorder;
        else if (item == "suggestive")
            k |= kSuggestive;
        else if (item == "all")
            k |= kAllKinds;
        else
            throw InputError("--kinds: unknown line kind '" + item +
                             "' (silhouette, crease, border, suggestive, all)");
    }
    if (k == 0) throw InputError("--kinds: name at least one line kind");
    return k;
}

LineMesh::LineMesh(const mesh::TriangleMesh& input, const LineOptions& o) : welded_(input) {
    if (!(o.crease_angle_deg >= 0.0f && o.crease_angle_deg <= 180.0f))
        throw InputError("crease angle must be in [0, 180] degrees");
    mesh::weld(welded_);
    mesh::compute_vertex_normals(welded_);
    radius_ = std::max(welded_.bounding_radius(), 1e-20f);
    const std::size_t nf = welded_.triangles.size();
    face_normals_.resize(nf);
    for (std::size_t f = 0; f < nf; ++f) {
        const auto& t = welded_.triangles[f];
        vec3 n = glm::cross(welded_.positions[t[1]] - welded_.positions[t[0]],
                            welded_.positions[t[2]] - welded_.positions[t[0]]);
        float len = glm::length(n);
        face_normals_[f] = len > 0.0f ? n / len : vec3(0.0f);
    }
    // Edges and their faces; an edge of more than two faces (non-manifold) keeps the first two.
    std::unordered_map<std::uint64_t, std::uint32_t> index;
    index.reserve(3 * nf / 2 + 1);
    for (std::size_t f = 0; f < nf; ++f)
        for (int k = 0; k < 3; ++k) {
            std::uint32_t a = welded_.triangles[f][k], b = welded_.triangles[f][(k + 1) % 3];
            auto [it, fresh] =
                index.try_emplace(edge_key(a, b), static_cast<std::uint32_t>(edges_.size()));
            if (fresh)
                edges_.push_back(
                    {std::min(a, b), std::max(a, b), static_cast<std::int32_t>(f), -1});
            else if (edges_[it->second].f1 < 0)
                edges_[it->second].f1 = static_cast<std::int32_t>(f);
        }
    const float cos_limit = std::cos(o.crease_angle_deg * 3.14159265358979f / 180.0f);
    for (auto& e : edges_)
        if (e.f1 >= 0) e.crease = glm::dot(face_normals_[e.f0], face_normals_[e.f1]) < cos_limit;
    // Smooth normals per corner: split the vertices along creases, then average.
    smooth_ = welded_;
    mesh::split_creases(smooth_, o.crease_angle_deg);
    mesh::compute_vertex_normals(smooth_);
    curv_ = mesh::estimate_curvatures(smooth_);
}

std::size_t LineMesh::crease_edge_count() const {
    return static_cast<std::size_t>(
        std::count_if(edges_.begin(), edges_.end(), [](const Edge& e) { return e.crease; }));
}

namespace {
// Depth and, when `ids` is given, the index of the nearest triangle per pixel (−1 for none).
// `s` and `binned` are scratch space, kept by the caller across frames.
void rasterize_depth(const mesh::TriangleMesh& m, const scene::Camera& cam, int width, int height,
                     std::vector<float>& depth, std::vector<std::int32_t>* ids,
                     std::vector<vec3>& s, std::vector<std::vector<std::uint32_t>>& binned) {
    depth.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), kInf);
    if (ids) ids->assign(depth.size(), -1);
    const Projector proj(cam, width, height);
    s.resize(m.positions.size());
    parallel_for(
        0, s.size(), [&](std::size_t i) { s[i] = proj(m.positions[i]); }, 4096);
    // Bin the triangles into bands of rows once; each band then rasterises its own list, so
    // the bands run in parallel and the result does not depend on scheduling.
    const int bands = std::max(1, std::min(height, 32));
    const float band_h = static_cast<float>(height) / static_cast<float>(bands);
    binned.resize(static_cast<std::size_t>(bands));
    for (auto& b : binned) b.clear();
    for (std::size_t f = 0; f < m.triangles.size(); ++f) {
        const auto& t = m.triangles[f];
        const vec3 a = s[t[0]], b = s[t[1]], c = s[t[2]];
        if (a.z <= 0.0f || b.z <= 0.0f || c.z <= 0.0f) continue;  // crosses the near plane
        const float miny = std::min({a.y, b.y, c.y}), maxy = std::max({a.y, b.y, c.y});
        const float minx = std::min({a.x, b.x, c.x}), maxx = std::max({a.x, b.x, c.x});
        if (maxy < 0.0f || miny >= static_cast<float>(height) || maxx < 0.0f ||
            minx >= static_cast<float>(width))
            continue;
        const int b0 = std::clamp(static_cast<int>(miny / band_h), 0, bands - 1);
        const int b1 = std::clamp(static_cast<int>(maxy / band_h), 0, bands - 1);
        for (int k = b0; k <= b1; ++k)
            binned[static_cast<std::size_t>(k)].push_back(static_cast<std::uint32_t>(f));
    }
    parallel_for(0, static_cast<std::size_t>(bands), [&](std::size_t band) {
        const int y0 = static_cast<int>(band) * height / bands;
        const int y1 = (static_cast<int>(band) + 1) * height / bands;
        for (std::uint32_t f : binned[band]) {
            const auto& t = m.triangles[f];
            const vec3 a = s[t[0]], b = s[t[1]], c = s[t[2]];
            const float minx = std::min({a.x, b.x, c.x}), maxx = std::max({a.x, b.x, c.x});
            const float miny = std::min({a.y, b.y, c.y}), maxy = std::max({a.y, b.y, c.y});
            const int ix0 = std::max(0, static_cast<int>(std::ceil(minx - 0.5f)));
            const int ix1 = std::min(width - 1, static_cast<int>(std::floor(maxx - 0.5f)));
            const int iy0 = std::max(y0, static_cast<int>(std::ceil(miny - 0.5f)));
            const int iy1 = std::min(y1 - 1, static_cast<int>(std::floor(maxy - 0.5f)));
            if (ix0 > ix1 || iy0 > iy1) continue;
            const float area = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
            if (!(std::abs(area) > 1e-12f)) continue;
            const float inv = 1.0f / area;
            // Depth is not linear in screen space in perspective; its inverse is.
            const bool affine = proj.orthographic;
            const float iw0 = affine ? a.z : 1.0f / a.z, iw1 = affine ? b.z : 1.0f / b.z,
                        iw2 = affine ? c.z : 1.0f / c.z;
            // Barycentrics are affine in the pixel position: step them along each row.
            const float d0x = -(c.y - b.y) * inv, d1x = -(a.y - c.y) * inv;
            for (int y = iy0; y <= iy1; ++y) {
                const float py = static_cast<float>(y) + 0.5f;
                const float px0 = static_cast<float>(ix0) + 0.5f;
                float w0 = ((b.x - px0) * (c.y - py) - (b.y - py) * (c.x - px0)) * inv;
                float w1 = ((c.x - px0) * (a.y - py) - (c.y - py) * (a.x - px0)) * inv;
                for (int x = ix0; x <= ix1; ++x, w0 += d0x, w1 += d1x) {
                    const float w2 = 1.0f - w0 - w1;
                    if (w0 < 0.0f || w1 < 0.0f || w2 < 0.0f) continue;
                    const float zi = w0 * iw0 + w1 * iw1 + w2 * iw2;
                    const float z = affine ? zi : 1.0f / zi;
                    const std::size_t at = static_cast<std::size_t>(y) * width + x;
                    if (z < depth[at]) {
                        depth[at] = z;
                        if (ids) (*ids)[at] = static_cast<std::int32_t>(f);
                    }
                }
            }
        }
    });
}
}  // namespace

std::vector<float> depth_buffer(const mesh::TriangleMesh& m, const scene::Camera& cam, int width,
                                int height) {
    std::vector<float> depth;
    std::vector<vec3> screen;
    std::vector<std::vector<std::uint32_t>> binned;
    rasterize_depth(m, cam, width, height, depth, nullptr, screen, binned);
    return depth;
}

struct LineWorkspace::Buffers {
    std::vector<float> depth;
    std::vector<std::int32_t> face_id;
    std::vector<vec3> screen;
    std::vector<std::vector<std::uint32_t>> binned;
    std::vector<float> ndotv, kr, dwkr;
    std::vector<Segment> segments;
    std::vector<std::vector<Segment>> parts;
    std::vector<Touch> touch;
    std::vector<std::pair<std::uint64_t, std::uint32_t>> ends;
};

LineWorkspace::LineWorkspace() : buffers_(std::make_unique<Buffers>()) {}
LineWorkspace::~LineWorkspace() = default;

class Extractor {
  public:
    Extractor(const LineMesh& lm, const scene::Camera& cam, int width, int height,
              const LineOptions& o, LineWorkspace::Buffers& ws)
        : lm_(lm),
          cam_(cam),
          width_(width),
          height_(height),
          o_(o),
          ws_(ws),
          segments_(ws.segments),
          depth_(ws.depth),
          face_id_(ws.face_id),
          proj_(cam, width, height) {}

    drawing::Drawing run(LineStats* stats) {
        collect_segments();
        rasterize_depth(lm_.welded_, cam_, width_, height_, depth_, &face_id_, ws_.screen,
                        ws_.binned);
        drawing::Drawing d;
        d.width = static_cast<float>(width_), d.height = static_cast<float>(height_);
        LineStats st;
        st.segments = segments_.size();
        // Chains are independent: emit them in parallel, then gather in chain order.
        const std::vector<Chain> all = chains();
        std::vector<std::vector<drawing::Stroke>> parts(all.size());
        std::vector<LineStats> part_stats(all.size());
        parallel_for(
            0, all.size(), [&](std::size_t i) { emit(all[i], parts[i], part_stats[i]); }, 16);
        for (std::size_t i = 0; i < all.size(); ++i) {
            for (auto& s : parts[i]) d.strokes.push_back(std::move(s));
            st.hidden_strokes += part_stats[i].hidden_strokes;
            for (int k = 0; k < 4; ++k) st.by_kind[k] += part_stats[i].by_kind[k];
        }
        st.strokes = d.strokes.size();
        for (std::size_t i = 0; i < d.strokes.size(); ++i) d.strokes[i].id = static_cast<int>(i);
        if (stats) *stats = st;
        return d;
    }

  private:
    void collect_segments() {
        segments_.clear();
        const auto& W = lm_.welded_;
        const auto& S = lm_.smooth_;
        // Toward the viewer, not normalised: toward the eye, or against the view axis when the
        // view is orthographic.
        const vec3 eye = cam_.eye, back = -cam_.focal_axis();
        const bool ortho = cam_.orthographic;
        auto viewer = [&](const vec3& p) { return ortho ? back : eye - p; };
        const std::size_t ns = S.positions.size();
        const bool want_sil = o_.kinds & kSilhouette, want_sug = o_.kinds & kSuggestive;
        auto& ndotv = ws_.ndotv;
        auto& kr = ws_.kr;
        auto& dwkr = ws_.dwkr;
        ndotv.resize(ns);
        parallel_for(
            0, ns,
            [&](std::size_t i) {
                ndotv[i] = glm::dot(S.normals[i], glm::normalize(viewer(S.positions[i])));
            },
            4096);
        if (want_sug) {
            kr.resize(ns), dwkr.resize(ns);
            const auto& C = lm_.curv_;
            parallel_for(
                0, ns,
                [&](std::size_t i) {
                    const vec3 v = glm::normalize(viewer(S.positions[i]));
                    const vec3 n = S.normals[i];
                    const float ndv = glm::dot(n, v);
                    const vec3 w = v - ndv * n;
                    const float sw = glm::length(w);
                    if (!(sw > 1e-6f)) {  // looking straight down the normal: κ_r undefined
                        kr[i] = 1.0f, dwkr[i] = 0.0f;
                        return;
                    }
                    const float u1 = glm::dot(w, C.dir1[i]) / sw, u2 = glm::dot(w, C.dir2[i]) / sw;
                    kr[i] = C.k1[i] * u1 * u1 + C.k2[i] * u2 * u2;
                    const glm::vec4 c = C.dcurv[i];
                    const float www = c[0] * u1 * u1 * u1 + 3.0f * c[1] * u1 * u1 * u2 +
                                      3.0f * c[2] * u1 * u2 * u2 + c[3] * u2 * u2 * u2;
                    // D_w κ_r at κ_r = 0 (DeCarlo et al. 2004): C(ŵ,ŵ,ŵ) + 2 K cot θ.
                    dwkr[i] = www + 2.0f * C.k1[i] * C.k2[i] * ndv / sw;
                },
                4096);
        }
        const float sug_min = o_.suggestive_threshold / (lm_.radius_ * lm_.radius_);
        gather(W.triangles.size(), [&](std::size_t f, std::vector<Segment>& out) {
            const auto& wt = W.triangles[f];
            const auto& st = S.triangles[f];
            const std::uint32_t object = W.vertex_object.empty() ? 0 : W.vertex_object[wt[0]];
            auto zero_set = [&](const std::vector<float>& val, int kind, bool suggestive) {
                int found = 0;
                vec3 p[2];
                std::uint64_t key[2];
                float dw[2] = {0, 0}, nv[2] = {0, 0};
                for (int k = 0; k < 3 && found < 2; ++k) {
                    const int j = (k + 1) % 3;
                    // Orient the edge by welded id, so both faces sharing it compute the
                    // same crossing bit for bit (and chains close exactly).
                    const bool flip = wt[k] > wt[j];
                    const std::uint32_t ia = flip ? st[j] : st[k], ib = flip ? st[k] : st[j];
                    const float va = val[ia], vb = val[ib];
                    if ((va >= 0.0f) == (vb >= 0.0f)) continue;
                    const float t = va / (va - vb);
                    p[found] = glm::mix(S.positions[ia], S.positions[ib], t);
                    key[found] = crossing_key(edge_key(wt[k], wt[j]), kind);
                    if (suggestive) {
                        dw[found] = glm::mix(dwkr[ia], dwkr[ib], t);
                        nv[found] = glm::mix(ndotv[ia], ndotv[ib], t);
                    }
                    ++found;
                }
                if (found != 2) return;
                if (suggestive &&
                    !(dw[0] > sug_min && dw[1] > sug_min && nv[0] > 0.0f && nv[1] > 0.0f))
                    return;
                out.push_back({key[0], key[1], p[0], p[1], kind, object});
            };
            if (want_sil) zero_set(ndotv, 0, false);
            if (want_sug) zero_set(kr, 3, true);
        });
        // Edges: creases, borders, and crease edges on the silhouette (one face toward the
        // eye, the other away), which are silhouettes.
        gather(lm_.edges_.size(), [&](std::size_t i, std::vector<Segment>& out) {
            const auto& e = lm_.edges_[i];
            const std::uint32_t object = W.vertex_object.empty() ? 0 : W.vertex_object[e.v0];
            const vec3 a = W.positions[e.v0], b = W.positions[e.v1];
            int kind = -1;
            if (e.f1 < 0) {
                if (o_.kinds & kBorder) kind = 2;
            } else if (e.crease) {
                const vec3 mid = 0.5f * (a + b);
                const bool front0 = glm::dot(lm_.face_normals_[e.f0], viewer(mid)) > 0.0f;
                const bool front1 = glm::dot(lm_.face_normals_[e.f1], viewer(mid)) > 0.0f;
                if (front0 != front1 && want_sil)
                    kind = 0;
                else if (o_.kinds & kCrease)
                    kind = 1;
            }
            if (kind < 0) return;
            out.push_back({vertex_key(e.v0, kind), vertex_key(e.v1, kind), a, b, kind, object});
        });
    }

    // Call item(i, out) for i in [0, n) in parallel chunks and append the chunks' segments in
    // order, so the result does not depend on scheduling.
    template <class Item>
    void gather(std::size_t n, Item item) {
        const std::size_t chunks = std::clamp<std::size_t>(n / 4096, 1, 64);
        auto& parts = ws_.parts;
        parts.resize(chunks);
        parallel_for(0, chunks, [&](std::size_t c) {
            parts[c].clear();
            for (std::size_t i = c * n / chunks; i < (c + 1) * n / chunks; ++i) item(i, parts[c]);
        });
        for (std::size_t c = 0; c < chunks; ++c)
            segments_.insert(segments_.end(), parts[c].begin(), parts[c].end());
    }

    struct Chain {
        std::vector<vec3> points;
        bool closed = false;
        int kind = 0;
        std::uint32_t object = 0;
    };

    std::vector<Chain> chains() {
        // End key → segments touching it, in segment order (deterministic).
        // Sorted (key, segment) pairs: the segments at a key are a contiguous run.
        auto& ends = ws_.ends;
        ends.clear();
        for (std::uint32_t i = 0; i < segments_.size(); ++i) {
            ends.push_back({segments_[i].ka, i});
            ends.push_back({segments_[i].kb, i});
        }
        std::sort(ends.begin(), ends.end());
        // Per segment end (2 i + 0 for ka, 2 i + 1 for kb): the segments sharing its key.
        auto& touch = ws_.touch;
        touch.assign(2 * segments_.size(), Touch{});
        for (std::size_t g = 0; g < ends.size();) {
            std::size_t h = g;
            while (h < ends.size() && ends[h].first == ends[g].first) ++h;
            Touch t;
            t.n = static_cast<std::uint32_t>(h - g);
            t.s0 = ends[g].second;
            t.s1 = h - g > 1 ? ends[g + 1].second : 0;
            for (std::size_t k = g; k < h; ++k) {
                const std::uint32_t i = ends[k].second;
                touch[2 * i + (segments_[i].ka == ends[g].first ? 0 : 1)] = t;
            }
            g = h;
        }
        // The segments at `key`, known to be an end of segment `seg`.
        auto at_end = [&](std::uint32_t seg, std::uint64_t key) {
            return touch[2 * seg + (segments_[seg].ka == key ? 0 : 1)];
        };
        std::vector<char> used(segments_.size(), 0);
        // Continue from `key`, the free end of segment `seg`, appending points. Returns true
        // when the walk came back to `stop` (a loop).
        auto extend = [&](std::uint32_t seg, std::uint64_t key, std::vector<vec3>& pts,
                          std::uint64_t stop) {
            while (key != stop) {
                const Touch list = at_end(seg, key);
                if (list.size() != 2) return false;  // an end, or a junction
                std::uint32_t next = used[list.s0] ? list.s1 : list.s0;
                if (used[next]) return false;
                used[next] = 1;
                const Segment& s = segments_[next];
                seg = next;
                if (s.ka == key) {
                    pts.push_back(s.b);
                    key = s.kb;
                } else {
                    pts.push_back(s.a);
                    key = s.ka;
                }
            }
            return true;
        };
        std::vector<Chain> out;
        // Open chains first, from their ends, then what is left: loops.
        for (int pass = 0; pass < 2; ++pass)
            for (std::uint32_t i = 0; i < segments_.size(); ++i) {
                if (used[i]) continue;
                const Segment& s = segments_[i];
                const bool end_a = at_end(i, s.ka).size() != 2, end_b = at_end(i, s.kb).size() != 2;
                if (pass == 0 && !end_a && !end_b) continue;
                used[i] = 1;
                Chain c;
                c.kind = s.kind, c.object = s.object;
                std::uint64_t start = s.ka, key = s.kb;
                std::vector<vec3> fwd{s.a, s.b};
                if (end_b && !end_a) std::swap(start, key), fwd = {s.b, s.a};
                if (extend(i, key, fwd, start) && fwd.size() > 3) {
                    fwd.pop_back();  // back at the start: a loop
                    c.closed = true;
                    c.points = std::move(fwd);
                } else {
                    std::vector<vec3> back;
                    if (at_end(i, start).size() == 2) extend(i, start, back, ~0ull);
                    std::reverse(back.begin(), back.end());
                    back.insert(back.end(), fwd.begin(), fwd.end());
                    c.points = std::move(back);
                }
                out.push_back(std::move(c));
            }
        return out;
    }

    // 0 clipped (behind the eye or off the canvas), 1 visible, 2 hidden. A silhouette point
    // sits on a depth discontinuity, so it is compared with the farthest surface around it;
    // other lines with the surface under them, allowing for the depth change across a pixel.
    int visibility(vec3 p, bool silhouette, std::uint32_t object) const {
        const vec3 s = proj_(p);
        if (s.z <= 0.0f || s.x < 0.0f || s.y < 0.0f || s.x >= static_cast<float>(width_) ||
            s.y >= static_cast<float>(height_))
            return 0;
        const int x = static_cast<int>(s.x), y = static_cast<int>(s.y);
        const float here = depth_[static_cast<std::size_t>(y) * width_ + x];
        float far_d = 0.0f, lo = kInf, hi = 0.0f;
        bool self = false;  // a silhouette point next to the face in front of it
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
                int xx = std::clamp(x + dx, 0, width_ - 1), yy = std::clamp(y + dy, 0, height_ - 1);
                const float d = depth_[static_cast<std::size_t>(yy) * width_ + xx];
                far_d = std::max(far_d, d);
                if (d < kInf) lo = std::min(lo, d), hi = std::max(hi, d);
                if (silhouette && !self)
                    self = next_to_face(p, face_id_[static_cast<std::size_t>(yy) * width_ + xx],
                                        object);
            }
        const float tol = o_.depth_tolerance * lm_.radius_;
        // The smooth silhouette of a coarse mesh runs a little behind the mesh's own faces
        // around it: those do not hide it, only surfaces farther along the mesh do.
        if (silhouette) return s.z <= far_d + tol || self ? 1 : 2;
        const float slack = tol + (hi > lo ? 0.5f * (hi - lo) : 0.0f);
        return s.z <= here + slack ? 1 : 2;
    }

    // Whether p lies within one edge length of a vertex of face f, a face of p's own object (a
    // large face of another object in front, a bumper before a wheel, hides it).
    bool next_to_face(vec3 p, std::int32_t f, std::uint32_t object) const {
        if (f < 0) return false;
        const auto& t = lm_.welded_.triangles[static_cast<std::size_t>(f)];
        const auto& objects = lm_.welded_.vertex_object;
        if (t[0] < objects.size() && objects[t[0]] != object) return false;
        const auto& P = lm_.welded_.positions;
        const float e = std::max({glm::distance(P[t[0]], P[t[1]]), glm::distance(P[t[1]], P[t[2]]),
                                  glm::distance(P[t[2]], P[t[0]])});
        return std::min({glm::distance(p, P[t[0]]), glm::distance(p, P[t[1]]),
                         glm::distance(p, P[t[2]])}) <= e;
    }

    void emit(const Chain& c, std::vector<drawing::Stroke>& out, LineStats& st) const {
        // Walk the chain in steps of about a pixel, splitting where visibility changes.
        std::vector<vec3> pts = c.points;
        if (c.closed) pts.push_back(pts.front());
        struct Run {
            int vis;
            std::vector<vec2> p;
        };
        std::vector<Run> runs;
        auto add = [&](int vis, vec3 world) {
            const vec3 s = proj_(world);
            if (runs.empty() || runs.back().vis != vis) {
                if (!runs.empty() && vis != 0 && runs.back().vis != 0)
                    runs.back().p.push_back(vec2(s));  // join the pieces at the change
                runs.push_back({vis, {}});
            }
            if (vis != 0) runs.back().p.push_back(vec2(s));
        };
        const bool sil = c.kind == 0;
        int prev = visibility(pts[0], sil, c.object);
        add(prev, pts[0]);
        for (std::size_t i = 1; i < pts.size(); ++i) {
            const vec3 a = pts[i - 1], b = pts[i];
            const vec3 sa = proj_(a), sb = proj_(b);
            const float len =
                (sa.z > 0.0f && sb.z > 0.0f) ? glm::distance(vec2(sa), vec2(sb)) : 1.0f;
            const int n = std::clamp(static_cast<int>(std::ceil(len)), 1, 4096);
            for (int k = 1; k <= n; ++k) {
                const float t = static_cast<float>(k) / static_cast<float>(n);
                const int vis = visibility(glm::mix(a, b, t), sil, c.object);
                if (vis != prev) {
                    // The change lies between the previous sample and this one: bisect.
                    float lo = static_cast<float>(k - 1) / static_cast<float>(n), hi = t;
                    for (int it = 0; it < 6; ++it) {
                        float mid = 0.5f * (lo + hi);
                        (visibility(glm::mix(a, b, mid), sil, c.object) == prev ? lo : hi) = mid;
                    }
                    add(vis, glm::mix(a, b, hi));
                    prev = vis;
                }
                if (k == n) add(vis, b);
            }
        }
        const auto& names = lm_.welded_.object_names;
        const std::string object = c.object < names.size() && !names[c.object].empty()
                                       ? names[c.object]
                                       : "object " + std::to_string(c.object);
        for (auto& r : runs) {
            if (r.vis == 0 || r.p.size() < 2) continue;
            if (r.vis == 2 && !o_.keep_hidden) continue;
            // Drop repeated points.
            std::vector<vec2> p;
            for (vec2 q : r.p)
                if (p.empty() || glm::distance(p.back(), q) > 1e-4f) p.push_back(q);
            float len = 0.0f;
            for (std::size_t i = 1; i < p.size(); ++i) len += glm::distance(p[i - 1], p[i]);
            if (p.size() < 2 || len < o_.min_length_px) continue;
            drawing::Stroke s;
            s.nature = nature_of(c.kind);
            s.category = r.vis == 2 ? "hidden/" + object : object;
            const bool whole_loop = c.closed && runs.size() == 1;
            s.closed = whole_loop;
            if (whole_loop) p.pop_back();
            const glm::vec4 color = r.vis == 2 ? glm::vec4(0.45f, 0.45f, 0.45f, 1.0f)
                                               : glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
            for (vec2 q : p) s.samples.push_back({q, o_.stroke_width, 0.0f, color});
            if (r.vis == 2)
                ++st.hidden_strokes;
            else
                ++st.by_kind[c.kind];
            out.push_back(std::move(s));
        }
    }

    const LineMesh& lm_;
    const scene::Camera& cam_;
    int width_, height_;
    const LineOptions& o_;
    LineWorkspace::Buffers& ws_;
    std::vector<Segment>& segments_;
    std::vector<float>& depth_;
    std::vector<std::int32_t>& face_id_;
    Projector proj_;
};

drawing::Drawing extract_lines(const LineMesh& mesh, const scene::Camera& camera, int width,
                               int height, const LineOptions& options, LineStats* stats,
                               LineWorkspace* workspace) {
    if (width < 1 || height < 1 || width > 16384 || height > 16384)
        throw InputError("line drawing size must be within 1..16384 pixels a side");
    LineWorkspace local;
    Extractor e(mesh, camera, width, height, options,
                workspace ? *workspace->buffers_ : *local.buffers_);
    return e.run(stats);
}

nlohmann::json stats_json(const LineStats& st) {
    return {{"strokes", st.strokes},       {"hidden_strokes", st.hidden_strokes},
            {"silhouette", st.by_kind[0]}, {"crease", st.by_kind[1]},
            {"border", st.by_kind[2]},     {"suggestive", st.by_kind[3]}};
}

}  // namespace depict::render::lines
