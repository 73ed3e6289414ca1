// Objects moving on their own: the description's parts and their errors; the model matrices
// (a spin keeps its centre and turns a point by the right angle, moves are in radii, scales
// are geometric in time, moves compose in order, t = 0 is the identity).
#include "depict/scene/object_motion.h"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "depict/core/error.h"
#include "depict/mesh/mesh.h"
#include "depict/mesh/procedural.h"

namespace depict::scene {
namespace {

glm::vec3 apply(const glm::mat4& m, glm::vec3 p) { return glm::vec3(m * glm::vec4(p, 1.0f)); }
float dist(glm::vec3 a, glm::vec3 b) { return glm::length(a - b); }

TEST(ObjectMotion, SpinTurnsAboutTheObjectsCentre) {
    const ObjectMotion m = ObjectMotion::parse("1:spin:90,y", 2);
    const std::vector<glm::vec3> centres = {{0, 0, 0}, {2, 0, 0}};
    const auto models = m.at(1.0f, centres, 1.0f);
    ASSERT_EQ(models.size(), 2u);
    EXPECT_EQ(models[0], glm::mat4(1.0f));  // object 0 has no move
    EXPECT_LT(dist(apply(models[1], {2, 0, 0}), {2, 0, 0}), 1e-6f);
    // +90° about +y takes +x to −z, around the centre (2, 0, 0).
    EXPECT_LT(dist(apply(models[1], {3, 0, 0}), {2, 0, -1}), 1e-6f);
    const auto half = m.at(0.5f, centres, 1.0f);
    const glm::vec3 q = apply(half[1], {3, 0, 0}) - glm::vec3(2, 0, 0);
    EXPECT_NEAR(glm::degrees(std::atan2(-q.z, q.x)), 45.0f, 1e-4f);
    for (const auto& mm : m.at(0.0f, centres, 1.0f)) EXPECT_EQ(mm, glm::mat4(1.0f));
}

TEST(ObjectMotion, AxisByNumbersIsNormalised) {
    const ObjectMotion m = ObjectMotion::parse("0:spin:180,0,0,5", 1);
    const auto models = m.at(1.0f, {{0, 0, 0}}, 1.0f);
    EXPECT_LT(dist(apply(models[0], {1, 0, 0}), {-1, 0, 0}), 1e-5f);  // about z
    EXPECT_LT(dist(apply(models[0], {0, 0, 1}), {0, 0, 1}), 1e-5f);
}

TEST(ObjectMotion, MoveIsInRadiiAndScaleIsGeometric) {
    const ObjectMotion m = ObjectMotion::parse("*:move:1,0,0+0:scale:4", 2);
    const std::vector<glm::vec3> centres = {{0, 0, 0}, {5, 0, 0}};
    const auto end = m.at(1.0f, centres, 2.0f);
    EXPECT_LT(dist(apply(end[1], {5, 0, 0}), {7, 0, 0}), 1e-5f);  // moved 1 radius = 2
    // Object 0 moved to (2, 0, 0), then scaled ×4 about its moved centre.
    EXPECT_LT(dist(apply(end[0], {0, 0, 0}), {2, 0, 0}), 1e-5f);
    EXPECT_LT(dist(apply(end[0], {1, 0, 0}), {6, 0, 0}), 1e-5f);
    const auto half = m.at(0.5f, centres, 2.0f);
    // At t = ½: moved 1, scaled 4^½ = 2 about (1, 0, 0).
    EXPECT_LT(dist(apply(half[0], {1, 0, 0}), {3, 0, 0}), 1e-5f);
}

TEST(ObjectMotion, BadDescriptionsNameTheirPart) {
    auto fails = [](const std::string& spec, const std::string& needle, std::size_t objects = 2) {
        try {
            ObjectMotion::parse(spec, objects);
            ADD_FAILURE() << spec << " was accepted";
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find(needle), std::string::npos)
                << spec << ": " << e.what();
        }
    };
    fails("spin:90", "OBJECT:KIND:ARGS");
    fails("2:spin:90", "object 2 does not exist");
    fails("-1:spin:90", "not an object id");
    fails("a:spin:90", "not an object id");
    fails("0:twirl:90", "unknown kind 'twirl'");
    fails("0:spin:abc", "'abc' is not a number");
    fails("0:spin:90,w", "axis 'w'");
    fails("0:spin:90,0,0,0", "the axis is zero");
    fails("0:spin:", "spin needs");
    fails("0:move:1,2", "move takes DX,DY,DZ");
    fails("0:scale:0", "must be > 0");
    fails("0:scale:-2", "must be > 0");
    fails("0:spin:90+", "OBJECT:KIND:ARGS");
    fails("0:spin:nan", "is not a number");
    EXPECT_TRUE(ObjectMotion::parse("", 2).empty());
}

TEST(ObjectMotion, PosedMeshMovesEachObjectAndKeepsUnitNormals) {
    const mesh::TriangleMesh pair = mesh::make_pair();
    ASSERT_EQ(pair.object_count(), 2u);
    const auto bounds = mesh::object_bounds(pair);
    ASSERT_EQ(bounds.size(), 2u);
    EXPECT_NEAR(bounds[0].center().x, -1.4f, 1e-4f);
    EXPECT_NEAR(bounds[1].center().x, 1.4f, 1e-4f);
    const ObjectMotion m = ObjectMotion::parse("1:move:0,1,0+1:scale:2+0:spin:37,1,2,3", 2);
    const std::vector<glm::vec3> centres = {bounds[0].center(), bounds[1].center()};
    const auto models = m.at(1.0f, centres, 1.0f);
    const mesh::TriangleMesh moved = mesh::posed(pair, models);
    const auto after = mesh::object_bounds(moved);
    EXPECT_LT(dist(after[0].center(), bounds[0].center()), 0.05f);  // spun in place
    EXPECT_LT(dist(after[1].center(), bounds[1].center() + glm::vec3(0, 1, 0)), 1e-4f);
    EXPECT_NEAR(after[1].extent().x, 2.0f * bounds[1].extent().x, 1e-3f);
    for (std::size_t i = 0; i < moved.normals.size(); ++i) {
        ASSERT_NEAR(glm::length(moved.normals[i]), 1.0f, 1e-5f);
        // The sphere's normals stay radial from its moved centre.
        if (moved.vertex_object[i] == 1) {
            const glm::vec3 r = glm::normalize(moved.positions[i] - after[1].center());
            ASSERT_GT(glm::dot(r, moved.normals[i]), 0.999f);
        }
    }
}

}  // namespace
}  // namespace depict::scene
