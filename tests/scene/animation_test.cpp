// Keyframe animation of a file's nodes, on hand-built hierarchies whose poses are known: keys
// interpolated (linear, rotations along the shorter arc), held outside them, composed from the
// parent down, and taken from the rest pose the vertices are stored in.
#include "depict/scene/animation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "depict/core/error.h"

namespace depict::scene {
namespace {

constexpr float kPi = 3.14159265358979f;

// A root, an arm translated (2, 0, 0) from it and turning about y, a hand translated (1, 0, 0)
// from the arm; the arm's keys turn it 0 → 180° over 2 s and lift it from y = 0 to y = 4; the
// one object hangs on the hand.
std::shared_ptr<mesh::NodeGraph> arm() {
    auto g = std::make_shared<mesh::NodeGraph>();
    mesh::Node root, a, hand;
    root.name = "root";
    a.name = "arm";
    a.parent = 0;
    a.translation = {2, 0, 0};
    a.local = glm::translate(glm::mat4(1.0f), a.translation);
    hand.name = "hand";
    hand.parent = 1;
    hand.translation = {1, 0, 0};
    hand.local = glm::translate(glm::mat4(1.0f), hand.translation);
    g->nodes = {root, a, hand};
    g->object_node = {2};
    mesh::NodeAnimation anim;
    anim.name = "lift";
    anim.duration = 2.0;
    mesh::NodeKeys k;
    k.node = 1;
    k.rotation_times = {0.0, 1.0, 2.0};
    k.rotations = {glm::angleAxis(0.0f, glm::vec3(0, 1, 0)),
                   glm::angleAxis(kPi / 2, glm::vec3(0, 1, 0)),
                   glm::angleAxis(kPi, glm::vec3(0, 1, 0))};
    k.position_times = {0.0, 2.0};
    k.positions = {{2, 0, 0}, {2, 4, 0}};
    anim.channels.push_back(k);
    g->animations.push_back(anim);
    return g;
}

TEST(FileAnimation, KeysAreInterpolatedAndComposedDownTheHierarchy) {
    const FileAnimation a(arm(), 0, 24.0);
    EXPECT_EQ(a.frame_count(), 49);  // 2 s at 24 frames a second, both ends
    EXPECT_DOUBLE_EQ(a.time(12), 0.5);
    // The hand's origin: the arm's position plus the arm's rotation of (1, 0, 0).
    for (const double t : {0.0, 0.5, 1.0, 1.5, 2.0}) {
        const float angle = static_cast<float>(t) * kPi / 2;  // linear between the keys
        const glm::vec3 arm_at(2, 2 * static_cast<float>(t), 0);
        const glm::vec3 hand = arm_at + glm::vec3(std::cos(angle), 0, -std::sin(angle));
        const glm::mat4 w = a.node_worlds(t)[2];
        EXPECT_LT(glm::distance(glm::vec3(w[3]), hand), 1e-5f) << t;
        // The object's vertices are stored at the rest pose (the hand at (3, 0, 0)): the model
        // matrix takes that point to the hand's place now.
        const glm::mat4 m = a.object_models(t)[0];
        EXPECT_LT(glm::distance(glm::vec3(m * glm::vec4(3, 0, 0, 1)), hand), 1e-5f) << t;
    }
    // Outside the keys, the first and last held.
    EXPECT_LT(glm::distance(glm::vec3(a.node_worlds(-1.0)[2][3]), glm::vec3(3, 0, 0)), 1e-5f);
    EXPECT_LT(glm::distance(glm::vec3(a.node_worlds(9.0)[2][3]), glm::vec3(1, 4, 0)), 1e-5f);
}

// --animation-start: frame 0 is the animation's time `start` (a Blender export keys frame F at
// F / fps): the frames are those of a run from 0 shifted by start · fps, and fewer of them.
TEST(FileAnimation, AStartTimeShiftsTheFrames) {
    const FileAnimation from0(arm(), 0, 24.0), late(arm(), 0, 24.0, 0.5);
    EXPECT_DOUBLE_EQ(late.time(0), 0.5);
    EXPECT_DOUBLE_EQ(late.time(6), 0.75);
    EXPECT_EQ(late.frame_count(), 37);  // 0.5 s to 2 s at 24 frames a second, both ends
    for (int i : {0, 5, 36})
        EXPECT_EQ(late.object_models(late.time(i))[0], from0.object_models(from0.time(i + 12))[0])
            << i;
}

TEST(FileAnimation, RotationsTakeTheShorterArcAndCamerasFollowTheirNode) {
    auto g = arm();
    // 350° written as the key after 0°: the shorter arc is −10°, not +350°.
    auto& k = g->animations[0].channels[0];
    k.rotation_times = {0.0, 2.0};
    k.rotations = {glm::angleAxis(0.0f, glm::vec3(0, 1, 0)),
                   glm::angleAxis(350.0f * kPi / 180.0f, glm::vec3(0, 1, 0))};
    const FileAnimation a(g, 0, 24.0);
    const glm::mat4 w = a.node_worlds(1.0)[1];
    const glm::vec3 x = glm::normalize(glm::vec3(w[0]));
    EXPECT_NEAR(std::atan2(-x.z, x.x), -5.0f * kPi / 180.0f, 1e-4f);
    // A camera on the hand (at rest: at the hand's (3, 0, 0), looking down −z) moves and turns
    // with it.
    mesh::FileCamera c;
    c.node = 2;
    c.eye = {3, 0, 0};
    c.direction = {0, 0, -1};
    c.up = {0, 1, 0};
    const mesh::FileCamera at = a.camera(c, 2.0);
    const glm::mat4 hand = a.node_worlds(2.0)[2];
    EXPECT_LT(glm::distance(at.eye, glm::vec3(hand[3])), 1e-5f);
    EXPECT_LT(glm::distance(at.direction, glm::normalize(-glm::vec3(hand[2]))), 1e-5f);
    // A node without keys keeps its own transform; a file stating no rate counts in frames.
    g->animations[0].in_frames = true;
    g->animations[0].duration = 30.0;
    const FileAnimation frames(g, 0, 24.0);
    EXPECT_DOUBLE_EQ(frames.time(12), 12.0);
    EXPECT_EQ(frames.frame_count(), 31);
}

TEST(FileAnimation, FindAnimationByNameOrIndexListsThemOtherwise) {
    mesh::TriangleMesh m;
    m.nodes = arm();
    EXPECT_EQ(find_animation(m, "lift"), 0u);
    EXPECT_EQ(find_animation(m, "0"), 0u);
    try {
        find_animation(m, "walk");
        ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("its animations: 0 'lift' 2.00 s, 1 nodes"),
                  std::string::npos)
            << e.what();
    }
    EXPECT_THROW(find_animation(m, "1"), InputError);
    EXPECT_THROW(find_animation(mesh::TriangleMesh{}, "0"), InputError);
}

}  // namespace
}  // namespace depict::scene
