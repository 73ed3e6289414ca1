// Skinning and morph targets (mesh::Deformation played by scene::FileAnimation) on hand-built
// meshes whose poses are known: a strip on two bones bent by 90°, a target blended by keyed
// weights, the fitted similarity of a rigidly moved skin, and the deformation kept through
// weld, crease splitting and append.
#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "depict/mesh/mesh.h"
#include "depict/scene/animation.h"

namespace depict::scene {
namespace {

constexpr float kPi = 3.14159265358979f;

// A strip x ∈ [0, 1], y ∈ [0, 2] in rows of two vertices 0.5 apart, on a root bone and a
// joint at (0, 1, 0) that turns about z by `turn` radians at t = 1 (0 at t = 0): the rows at
// y ≤ 1 follow the root, the rows above the joint.
mesh::TriangleMesh strip(float turn) {
    mesh::TriangleMesh m;
    for (int r = 0; r <= 4; ++r)
        for (int c = 0; c <= 1; ++c) m.positions.emplace_back(c, 0.5f * r, 0.0f);
    for (std::uint32_t r = 0; r < 4; ++r) {
        const std::uint32_t a = 2 * r;
        m.triangles.push_back({a, a + 1, a + 3});
        m.triangles.push_back({a, a + 3, a + 2});
    }
    m.vertex_object.assign(m.positions.size(), 0);
    m.object_names = {"strip"};
    m.normals.assign(m.positions.size(), glm::vec3(0, 0, 1));
    auto g = std::make_shared<mesh::NodeGraph>();
    mesh::Node root, joint;
    root.name = "root";
    joint.name = "joint";
    joint.parent = 0;
    joint.translation = {0, 1, 0};
    joint.local = glm::translate(glm::mat4(1.0f), joint.translation);
    g->nodes = {root, joint};
    g->object_node = {0};
    mesh::NodeAnimation a;
    a.name = "bend";
    a.duration = 1.0;
    mesh::NodeKeys k;
    k.node = 1;
    k.rotation_times = {0.0, 1.0};
    k.rotations = {glm::quat(1, 0, 0, 0), glm::angleAxis(turn, glm::vec3(0, 0, 1))};
    a.channels.push_back(k);
    g->animations.push_back(a);
    m.nodes = g;
    auto d = std::make_shared<mesh::Deformation>();
    d->base = m.positions;
    d->bone_node = {0, 1};
    d->bone_offset = {glm::mat4(1.0f), glm::inverse(joint.local)};
    for (const auto& p : m.positions) {
        d->joints.emplace_back(0, 1, 0, 0);
        d->weights.push_back(p.y > 1.0f ? glm::vec4(0, 1, 0, 0) : glm::vec4(1, 0, 0, 0));
    }
    m.deformation = d;
    return m;
}

FileAnimation played(const mesh::TriangleMesh& m) {
    return FileAnimation(m.nodes, 0, 24.0, 0.0, std::make_shared<mesh::TriangleMesh>(m));
}

void expect_near(const glm::vec3& a, const glm::vec3& b, float tol, const char* what) {
    EXPECT_LT(glm::length(a - b), tol) << what << ": (" << a.x << ", " << a.y << ", " << a.z
                                       << ") vs (" << b.x << ", " << b.y << ", " << b.z << ")";
}

TEST(Deformation, ASkinnedStripBendsAboutItsJoint) {
    const mesh::TriangleMesh m = strip(kPi / 2);
    const FileAnimation a = played(m);
    ASSERT_TRUE(a.deforms());
    // At rest nothing moves; at 1 s the rows above the joint turn 90° about (0, 1, 0):
    // (x, y) → (1 − y, x) + (0, 1) − (1, 0)... i.e. (−(y − 1), 1 + x).
    const auto rest = a.deformed(0.0);
    for (std::size_t v = 0; v < m.positions.size(); ++v)
        expect_near(rest->world[v], m.positions[v], 1e-5f, "at rest");
    const auto bent = a.deformed(1.0);
    for (std::size_t v = 0; v < m.positions.size(); ++v) {
        const glm::vec3 p = m.positions[v];
        const glm::vec3 want = p.y > 1.0f ? glm::vec3(-(p.y - 1.0f), 1.0f + p.x, 0.0f) : p;
        expect_near(bent->world[v], want, 1e-5f, "bent");
        // The renderers' view of it: the fitted similarity times the local vertex.
        expect_near(glm::vec3(bent->fits[0] * glm::vec4(bent->local[v], 1.0f)), want, 1e-4f,
                    "fit · local");
    }
    // The turned rows' normals stay (0, 0, 1): a turn about z keeps the strip's plane.
    for (const auto& n : bent->local_normals) EXPECT_GT(std::abs(n.z), 0.999f);
    // Between the keys: 45° at 0.5 s (the rotation's shorter arc).
    const auto half = a.deformed(0.5);
    const float c = std::cos(kPi / 4), s = std::sin(kPi / 4);
    expect_near(half->world[9], glm::vec3(c * 1 - s * 1, 1 + s * 1 + c * 1, 0), 1e-4f, "45°");
}

TEST(Deformation, ARigidlyTurnedSkinFitsItsTurnExactly) {
    // Every vertex on the joint: the whole strip turns as one, so the fitted similarity is that
    // turn (about the joint) and the local vertices are the rest's.
    mesh::TriangleMesh m = strip(kPi / 3);
    auto d = std::make_shared<mesh::Deformation>(*m.deformation);
    for (auto& w : d->weights) w = glm::vec4(0, 1, 0, 0);
    m.deformation = d;
    const auto pose = played(m).deformed(1.0);
    const glm::mat4 want = glm::translate(glm::mat4(1.0f), glm::vec3(0, 1, 0)) *
                           glm::rotate(glm::mat4(1.0f), kPi / 3, glm::vec3(0, 0, 1)) *
                           glm::translate(glm::mat4(1.0f), glm::vec3(0, -1, 0));
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) EXPECT_NEAR(pose->fits[0][i][j], want[i][j], 1e-4f);
    for (std::size_t v = 0; v < m.positions.size(); ++v)
        expect_near(pose->local[v], m.positions[v], 1e-4f, "local = rest");
    // And the objects' models are the fit (what the pattern tracking and strokes follow).
    const auto models = played(m).object_models(1.0);
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) EXPECT_NEAR(models[0][i][j], want[i][j], 1e-4f);
}

TEST(Deformation, MorphTargetsBlendByTheirKeyedWeights) {
    // A target raising the top row by 1, its weight keyed 0 → 1 over 2 s, a second target with
    // no key keeping the file's weight 0.5 (it moves the bottom row by −2 in x).
    mesh::TriangleMesh m = strip(0.0f);
    auto d = std::make_shared<mesh::Deformation>();
    d->base = m.positions;
    mesh::Deformation::Target up{0, 0, 0.0f, std::vector<glm::vec3>(m.positions.size())};
    mesh::Deformation::Target left{0, 1, 0.5f, std::vector<glm::vec3>(m.positions.size())};
    up.delta[8] = up.delta[9] = glm::vec3(0, 1, 0);
    left.delta[0] = left.delta[1] = glm::vec3(-2, 0, 0);
    d->targets = {up, left};
    m.deformation = d;
    auto g = std::make_shared<mesh::NodeGraph>(*m.nodes);
    mesh::MorphKeys k;
    k.node = 0;
    k.targets = 1;
    k.times = {0.0, 2.0};
    k.weights = {0.0f, 1.0f};
    g->animations[0].morphs = {k};
    g->animations[0].channels.clear();
    m.nodes = g;
    const FileAnimation a = played(m);
    for (const double t : {0.0, 0.5, 2.0, 3.0}) {
        const float w = static_cast<float>(std::min(t, 2.0) / 2.0);
        const auto pose = a.deformed(t);
        expect_near(pose->world[8], glm::vec3(0, 2 + w, 0), 1e-5f, "raised by the keyed weight");
        expect_near(pose->world[0], glm::vec3(-1, 0, 0), 1e-5f, "moved by the file's weight");
        expect_near(pose->world[4], m.positions[4], 1e-6f, "untouched");
    }
}

TEST(Deformation, WeldCreasesAndAppendKeepIt) {
    mesh::TriangleMesh m = strip(kPi / 2);
    // Each vertex doubled (as a file with split normals stores it): welded back to one.
    mesh::TriangleMesh doubled = m;
    const auto n = static_cast<std::uint32_t>(m.positions.size());
    doubled.positions.insert(doubled.positions.end(), m.positions.begin(), m.positions.end());
    doubled.vertex_object.assign(doubled.positions.size(), 0);
    for (auto& t : doubled.triangles) t += glm::uvec3(n);  // the triangles use the copies
    auto d = std::make_shared<mesh::Deformation>(*m.deformation);
    d->base = doubled.positions;
    d->joints.insert(d->joints.end(), m.deformation->joints.begin(), m.deformation->joints.end());
    d->weights.insert(d->weights.end(), m.deformation->weights.begin(),
                      m.deformation->weights.end());
    doubled.deformation = d;
    mesh::weld(doubled);
    mesh::compute_vertex_normals(doubled);
    ASSERT_EQ(doubled.positions.size(), m.positions.size());
    ASSERT_EQ(doubled.deformation->weights.size(), m.positions.size());
    // Creases: a strip folded at its middle splits vertices; each copy deforms as its vertex.
    mesh::TriangleMesh folded = m;
    for (std::size_t v = 6; v < folded.positions.size(); ++v) folded.positions[v].z = 1.0f;
    auto fd = std::make_shared<mesh::Deformation>(*m.deformation);
    fd->base = folded.positions;
    folded.deformation = fd;
    const std::size_t added = mesh::split_creases(folded, 30.0f);
    mesh::compute_vertex_normals(folded);
    EXPECT_GT(added, 0u);
    ASSERT_EQ(folded.deformation->joints.size(), folded.positions.size());
    // Append: the other mesh's vertices do not deform.
    mesh::TriangleMesh joined = m;
    mesh::append(joined, m);
    mesh::compute_vertex_normals(joined);
    ASSERT_EQ(joined.deformation->weights.size(), joined.positions.size());
    for (const auto* mm : {&doubled, &folded, &joined}) {
        const auto pose = played(*mm).deformed(1.0);
        ASSERT_TRUE(pose);
        for (std::size_t v = 0; v < mm->positions.size(); ++v) {
            const glm::vec3 p = mm->positions[v];
            const bool skinned = v < m.positions.size() || mm == &folded;
            const glm::vec3 want =
                skinned && p.y > 1.0f ? glm::vec3(-(p.y - 1.0f), 1.0f + p.x, p.z) : p;
            expect_near(pose->world[v], want, 1e-4f, "kept");
        }
    }
}

}  // namespace
}  // namespace depict::scene
