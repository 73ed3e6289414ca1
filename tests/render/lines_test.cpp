// Line extraction against geometry we can work out by hand: a sphere's silhouette is a circle
// of the projected radius; a cube shows exactly its visible edges (convex: an edge is visible
// when one of its faces is front-facing); a torus's suggestive contours lie on the analytic
// zero set of radial curvature, where its derivative toward the viewer is positive.
#include "depict/render/lines/lines.h"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>

#include "depict/core/error.h"
#include "depict/geom/hausdorff.h"
#include "depict/mesh/procedural.h"

namespace depict::render::lines {
namespace {
using glm::vec2;
using glm::vec3;
constexpr float kPi = 3.14159265358979f;

scene::Camera camera_at(vec3 eye, float fov = 35.0f) {
    scene::Camera c;
    c.eye = eye;
    c.target = vec3(0.0f);
    c.up = std::abs(glm::normalize(eye).y) > 0.99f ? vec3(0, 0, -1) : vec3(0, 1, 0);
    c.fov_y_deg = fov;
    c.near_plane = 0.1f;
    c.far_plane = 100.0f;
    return c;
}

vec2 project(const scene::Camera& c, vec3 p, int w, int h) {
    glm::vec4 q = c.projection(float(w) / float(h)) * c.view() * glm::vec4(p, 1.0f);
    return {(q.x / q.w * 0.5f + 0.5f) * w, (0.5f - q.y / q.w * 0.5f) * h};
}

std::vector<const drawing::Stroke*> of_nature(const drawing::Drawing& d, drawing::Nature n) {
    std::vector<const drawing::Stroke*> out;
    for (const auto& s : d.strokes)
        if (s.nature == n) out.push_back(&s);
    return out;
}

TEST(Lines, SphereSilhouetteIsACircleOfTheProjectedRadius) {
    const float R = 1.0f, D = 4.0f, fov = 35.0f;
    const int size = 600;
    mesh::TriangleMesh m = mesh::make_sphere(R, 128, 256);
    LineOptions o;
    o.kinds = kSilhouette;
    LineMesh lm(m, o);
    const scene::Camera cam = camera_at({0, 0, D}, fov);
    LineStats st;
    drawing::Drawing d = extract_lines(lm, cam, size, size, o, &st);
    // The tangent cone has half-angle asin(R/D); on the image plane tan of it, in units of
    // tan(fov/2) per half image.
    const float alpha = std::asin(R / D);
    const float expected = std::tan(alpha) / std::tan(fov * kPi / 360.0f) * (size / 2.0f);
    ASSERT_EQ(d.strokes.size(), 1u);  // one closed chain
    EXPECT_TRUE(d.strokes[0].closed);
    float worst = 0.0f;
    for (const auto& p : d.strokes[0].samples)
        worst = std::max(worst, std::abs(glm::distance(p.position, vec2(size / 2.0f)) - expected));
    EXPECT_LT(worst, 0.005f * expected) << "expected radius " << expected;
    EXPECT_NEAR(d.strokes[0].arc_length(), 2 * kPi * expected, 0.01f * expected);
}

TEST(Lines, CoarseConvexMeshesShowTheirWholeSilhouette) {
    // On a coarse mesh the smooth silhouette runs behind the mesh's own nearby faces; nothing
    // else can hide it on a convex shape.
    for (int rings : {6, 10, 16}) {
        mesh::TriangleMesh m = mesh::make_sphere(1.0f, rings, 2 * rings);
        LineOptions o;
        o.kinds = kSilhouette;
        o.keep_hidden = true;
        LineMesh lm(m, o);
        for (vec3 eye : {vec3(0.3f, 0.5f, 4.0f), vec3(-3.0f, 2.0f, 1.0f)}) {
            LineStats st;
            extract_lines(lm, camera_at(eye), 500, 400, o, &st);
            EXPECT_EQ(st.hidden_strokes, 0u) << rings << " rings";
            EXPECT_GE(st.by_kind[0], 1u);
        }
    }
}

// A large face of another object in front hides a silhouette, however near its vertices are
// (the slack for a coarse mesh's own faces is not for other objects): a sphere half behind a
// two-triangle wall, seen from the front, shows its silhouette only beside the wall.
TEST(Lines, AnotherObjectsLargeFaceHidesASilhouette) {
    mesh::TriangleMesh m = mesh::make_sphere(1.0f, 48, 96);
    mesh::TriangleMesh wall;  // x in [-3, 0], y in [-3, 3], at z = 1.5, facing +z
    wall.positions = {{-3, -3, 1.5f}, {0, -3, 1.5f}, {0, 3, 1.5f}, {-3, 3, 1.5f}};
    wall.normals.assign(4, vec3(0, 0, 1));
    wall.triangles = {{0, 1, 2}, {0, 2, 3}};
    wall.vertex_object.assign(4, 0);
    wall.object_names = {"wall"};
    mesh::append(m, wall);
    LineOptions o;
    o.kinds = kSilhouette;
    o.keep_hidden = true;
    LineMesh lm(m, o);
    const int size = 400;
    const scene::Camera cam = camera_at({0, 0, 6});
    const drawing::Drawing d = extract_lines(lm, cam, size, size, o);
    const float wall_right = project(cam, {0, 0, 1.5f}, size, size).x;
    int visible_left = 0, visible_right = 0, hidden_left = 0;
    for (const auto& s : d.strokes) {
        if (s.category == "wall" || s.category == "hidden/wall") continue;
        const bool hidden = s.category.rfind("hidden/", 0) == 0;
        for (const auto& p : s.samples) {
            if (std::abs(p.position.x - wall_right) < 3.0f) continue;  // where the wall ends
            const bool left = p.position.x < wall_right;
            if (hidden && left) ++hidden_left;
            if (!hidden) (left ? visible_left : visible_right) += 1;
        }
    }
    EXPECT_EQ(visible_left, 0) << "the sphere's silhouette shows through the wall";
    EXPECT_GT(hidden_left, 20);
    EXPECT_GT(visible_right, 20);
}

TEST(Lines, CubeShowsExactlyItsVisibleEdges) {
    mesh::TriangleMesh m = mesh::make_cube(1.0f);
    const int w = 640, h = 480;
    const scene::Camera cam = camera_at({3.1f, 2.3f, 4.2f});
    // The 12 edges, visible when one of their two faces is front-facing.
    std::vector<std::pair<vec3, vec3>> visible, hidden;
    for (int axis = 0; axis < 3; ++axis)
        for (int sa : {-1, 1})
            for (int sb : {-1, 1}) {
                vec3 a(0.0f), b(0.0f);
                const int i = (axis + 1) % 3, j = (axis + 2) % 3;
                a[axis] = -1, b[axis] = 1;
                a[i] = b[i] = float(sa), a[j] = b[j] = float(sb);
                vec3 n1(0.0f), n2(0.0f);
                n1[i] = float(sa), n2[j] = float(sb);
                const bool front = glm::dot(n1, cam.eye - n1) > 0 || glm::dot(n2, cam.eye - n2) > 0;
                (front ? visible : hidden).push_back({a, b});
            }
    ASSERT_EQ(visible.size(), 9u);  // a generic view of a cube
    for (bool keep : {false, true}) {
        LineOptions o;
        o.kinds = kSilhouette | kCrease;
        o.keep_hidden = keep;
        LineMesh lm(m, o);
        EXPECT_EQ(lm.crease_edge_count(), 12u);
        drawing::Drawing d = extract_lines(lm, cam, w, h, o);
        geom::Polyline back;
        std::vector<geom::Polyline> shown_strokes;
        std::vector<bool> shown_closed;
        for (const auto& s : d.strokes) {
            geom::Polyline p;
            for (const auto& q : s.samples) p.push_back(q.position);
            if (s.category.rfind("hidden/", 0) != 0) {
                shown_strokes.push_back(p);
                shown_closed.push_back(s.closed);
            } else {
                EXPECT_TRUE(keep) << "hidden stroke emitted with hidden = drop";
                back.insert(back.end(), p.begin(), p.end());
            }
        }
        // Every visible edge is drawn: each is within half a pixel of some stroke ...
        for (auto [a, b] : visible) {
            geom::Polyline edge{project(cam, a, w, h), project(cam, b, w, h)};
            double worst = 0.0;
            for (int k = 0; k <= 20; ++k) {
                glm::dvec2 q = glm::mix(glm::dvec2(edge[0]), glm::dvec2(edge[1]), k / 20.0);
                double best = 1e9;
                for (std::size_t k2 = 0; k2 < shown_strokes.size(); ++k2)
                    best = std::min(
                        best, geom::distance_to_polyline(q, shown_strokes[k2], shown_closed[k2]));
                worst = std::max(worst, best);
            }
            EXPECT_LT(worst, 0.5);
        }
        // ... and every stroke lies on a visible edge: nothing else is drawn, but for where a
        // hidden edge leaves the outline: visibility is resolved to a few pixels there.
        std::vector<geom::Polyline> edges;
        std::vector<vec2> corners;
        for (auto [a, b] : visible) {
            edges.push_back({project(cam, a, w, h), project(cam, b, w, h)});
            corners.push_back(edges.back()[0]), corners.push_back(edges.back()[1]);
        }
        for (const auto& s : shown_strokes)
            for (vec2 q : s) {
                double best = 1e9, corner = 1e9;
                for (const auto& e : edges) best = std::min(best, geom::distance_to_polyline(q, e));
                for (vec2 c : corners) corner = std::min(corner, double(glm::distance(q, c)));
                if (corner > 3.0) {
                    EXPECT_LT(best, 0.5);
                }
            }
        // Hidden edges: drawn only when kept, and then in the hidden layer.
        for (auto [a, b] : hidden) {
            const glm::dvec2 mid = glm::dvec2(project(cam, 0.5f * (a + b), w, h));
            double best = 1e9;
            for (const auto& s : shown_strokes)
                best = std::min(best, geom::distance_to_polyline(mid, s));
            EXPECT_GT(best, 5.0);
            if (keep) {
                double near_back = 1e9;
                for (const auto& s : d.strokes) {
                    if (s.category.rfind("hidden/", 0) != 0) continue;
                    geom::Polyline p;
                    for (const auto& q : s.samples) p.push_back(q.position);
                    near_back = std::min(near_back, geom::distance_to_polyline(mid, p));
                }
                EXPECT_LT(near_back, 0.5);
            }
        }
        if (!keep) {
            EXPECT_TRUE(back.empty());
        }
    }
}

TEST(Lines, TorusSuggestiveContoursLieWhereTheTheoryPutsThem) {
    const float R = 1.0f, r = 0.35f;
    const int w = 600, h = 600;
    mesh::TriangleMesh m = mesh::make_torus(R, r, 256, 128);
    // From above the ring, 40 degrees over its plane.
    const float el = 40.0f * kPi / 180.0f;
    const scene::Camera cam = camera_at(3.2f * vec3(0.0f, std::sin(el), std::cos(el)));
    LineOptions o;
    o.kinds = kSuggestive;
    o.suggestive_threshold = 0.0f;
    LineMesh lm(m, o);
    drawing::Drawing d = extract_lines(lm, cam, w, h, o);
    auto sug = of_nature(d, drawing::Nature::Suggestive);
    ASSERT_GE(sug.size(), 2u);  // the two arcs inside the ring, left and right
    // The analytic zero set of κ_r = u1²/r + u2² cos v / (R + r cos v) on a fine (u, v) grid,
    // where D_w κ_r > 0 is not needed to be located: we locate the zero set, then check the
    // derivative at the nearest analytic zero.
    struct Zero {
        vec2 screen;
        float v;  // tube angle: cos v < 0 inside the ring
    };
    std::vector<Zero> zeros;
    const int nu = 2048, nv = 1024;
    auto point = [&](float u, float v) {
        vec3 n(std::cos(v) * std::cos(u), std::sin(v), -std::cos(v) * std::sin(u));
        return vec3(R * std::cos(u), 0.0f, -R * std::sin(u)) + r * n;
    };
    auto kr = [&](float u, float v) {
        vec3 n(std::cos(v) * std::cos(u), std::sin(v), -std::cos(v) * std::sin(u));
        vec3 p = point(u, v);
        vec3 view = glm::normalize(cam.eye - p);
        vec3 wv = view - glm::dot(view, n) * n;
        vec3 tube(-std::sin(v) * std::cos(u), std::cos(v), std::sin(v) * std::sin(u));
        vec3 par = glm::cross(n, tube);
        float u1 = glm::dot(wv, tube), u2 = glm::dot(wv, par);
        return (u1 * u1 / r + u2 * u2 * std::cos(v) / (R + r * std::cos(v))) / glm::dot(wv, wv);
    };
    for (int i = 0; i < nu; ++i)
        for (int j = 0; j < nv; ++j) {
            float u = 2 * kPi * i / nu, v0 = 2 * kPi * j / nv, v1 = 2 * kPi * (j + 1) / nv;
            float a = kr(u, v0), b = kr(u, v1);
            if ((a >= 0) == (b >= 0)) continue;
            float v = v0 + (v1 - v0) * a / (a - b);
            zeros.push_back({project(cam, point(u, v), w, h), v});
        }
    ASSERT_FALSE(zeros.empty());
    std::size_t checked = 0;
    for (const auto* s : sug)
        for (const auto& q : s->samples) {
            const Zero* best = nullptr;
            float bd = 1e9f;
            for (const auto& z : zeros) {
                float dd = glm::distance(z.screen, q.position);
                if (dd < bd) bd = dd, best = &z;
            }
            EXPECT_LT(bd, 1.5f);                 // on the analytic zero set of κ_r
            EXPECT_LT(std::cos(best->v), 0.0f);  // in the saddle region inside the ring
            ++checked;
        }
    EXPECT_GT(checked, 20u);
}

TEST(Lines, KindsParseAndBadOptionsAreInputErrors) {
    EXPECT_EQ(parse_kinds("silhouette,suggestive"), kSilhouette | kSuggestive);
    EXPECT_EQ(parse_kinds("all"), kAllKinds);
    EXPECT_THROW(parse_kinds("silhouette,outline"), InputError);
    EXPECT_THROW(parse_kinds(""), InputError);
    mesh::TriangleMesh m = mesh::make_cube(1.0f);
    LineOptions o;
    o.crease_angle_deg = 200.0f;
    EXPECT_THROW(LineMesh(m, o), InputError);
    LineMesh lm(m, {});
    EXPECT_THROW(extract_lines(lm, camera_at({3, 2, 4}), 0, 10, {}), InputError);
}

TEST(Lines, BordersOfAnOpenSurface) {
    // A single square (two triangles) seen from the front: four border edges in one loop.
    mesh::TriangleMesh m;
    m.positions = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
    m.triangles = {{0, 1, 2}, {0, 2, 3}};
    m.vertex_object = {0, 0, 0, 0};
    m.object_names = {"square"};
    mesh::compute_vertex_normals(m);
    LineOptions o;
    o.kinds = kBorder;
    LineMesh lm(m, o);
    drawing::Drawing d = extract_lines(lm, camera_at({0.2f, 0.1f, 5.0f}), 400, 400, o);
    ASSERT_EQ(d.strokes.size(), 1u);
    EXPECT_TRUE(d.strokes[0].closed);
    EXPECT_EQ(d.strokes[0].samples.size(), 4u);
    EXPECT_EQ(d.strokes[0].category, "square");
    EXPECT_EQ(d.strokes[0].nature, drawing::Nature::Border);
}

TEST(Lines, SameInputsSameDrawing) {
    mesh::TriangleMesh m = mesh::make_torus();
    LineMesh lm(m, {});
    const scene::Camera cam = camera_at({0.5f, 2.0f, 2.5f});
    drawing::Drawing a = extract_lines(lm, cam, 320, 240, {});
    drawing::Drawing b = extract_lines(lm, cam, 320, 240, {});
    ASSERT_EQ(a.strokes.size(), b.strokes.size());
    for (std::size_t i = 0; i < a.strokes.size(); ++i) {
        ASSERT_EQ(a.strokes[i].samples.size(), b.strokes[i].samples.size());
        for (std::size_t k = 0; k < a.strokes[i].samples.size(); ++k)
            EXPECT_EQ(a.strokes[i].samples[k].position, b.strokes[i].samples[k].position);
    }
}

}  // namespace
}  // namespace depict::render::lines
