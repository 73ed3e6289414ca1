#include "depict/scene/animation.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "depict/core/check.h"
#include "depict/core/error.h"

namespace depict::scene {
namespace {

// The key segment holding t and the fraction along it; before the first key or after the last,
// that key held.
template <class T, class Mix>
T sample(const std::vector<double>& times, const std::vector<T>& values, double t, Mix mix) {
    if (t <= times.front()) return values.front();
    if (t >= times.back()) return values.back();
    const std::size_t i = static_cast<std::size_t>(std::upper_bound(times.begin(), times.end(), t) -
                                                   times.begin());  // times[i-1] ≤ t < times[i]
    const double a = (t - times[i - 1]) / (times[i] - times[i - 1]);
    return mix(values[i - 1], values[i], static_cast<float>(a));
}

glm::mat4 keyed_local(const mesh::Node& n, const mesh::NodeKeys& k, double t) {
    auto lerp = [](const glm::vec3& a, const glm::vec3& b, float s) { return glm::mix(a, b, s); };
    const glm::vec3 p =
        k.positions.empty() ? n.translation : sample(k.position_times, k.positions, t, lerp);
    const glm::vec3 s = k.scales.empty() ? n.scale : sample(k.scale_times, k.scales, t, lerp);
    const glm::quat r = k.rotations.empty() ? n.rotation
                                            : sample(k.rotation_times, k.rotations, t,
                                                     [](const glm::quat& a, const glm::quat& b,
                                                        float u) { return glm::slerp(a, b, u); });
    return glm::translate(glm::mat4(1.0f), p) * glm::mat4_cast(glm::normalize(r)) *
           glm::scale(glm::mat4(1.0f), s);
}

}  // namespace

FileAnimation::FileAnimation(std::shared_ptr<const mesh::NodeGraph> graph, std::size_t index,
                             double fps, double start)
    : graph_(std::move(graph)), index_(index), fps_(fps), start_(start) {
    DEPICT_CHECK(graph_ && index_ < graph_->animations.size() && fps_ > 0.0 &&
                 std::isfinite(start_));
    keyed_.assign(graph_->nodes.size(), -1);
    const auto& channels = animation().channels;
    for (std::size_t c = 0; c < channels.size(); ++c)
        keyed_[static_cast<std::size_t>(channels[c].node)] = static_cast<int>(c);
    std::vector<glm::mat4> rest(graph_->nodes.size());
    for (std::size_t i = 0; i < rest.size(); ++i) {
        const mesh::Node& n = graph_->nodes[i];
        rest[i] = n.parent < 0 ? n.local : rest[static_cast<std::size_t>(n.parent)] * n.local;
    }
    for (const glm::mat4& w : rest) rest_inverse_.push_back(glm::inverse(w));
}

double FileAnimation::time(int frame) const {
    return start_ + (animation().in_frames ? static_cast<double>(frame) : frame / fps_);
}

int FileAnimation::frame_count() const {
    const double d = animation().duration - start_;
    const double frames = animation().in_frames ? d : d * fps_;
    return static_cast<int>(std::clamp(std::floor(frames + 1e-6), 0.0, 99999.0)) + 1;
}

std::vector<glm::mat4> FileAnimation::node_worlds(double t) const {
    const auto& nodes = graph_->nodes;
    const auto& channels = animation().channels;
    std::vector<glm::mat4> world(nodes.size());
    for (std::size_t i = 0; i < nodes.size(); ++i) {
        const mesh::Node& n = nodes[i];
        const glm::mat4 local =
            keyed_[i] < 0 ? n.local
                          : keyed_local(n, channels[static_cast<std::size_t>(keyed_[i])], t);
        world[i] = n.parent < 0 ? local : world[static_cast<std::size_t>(n.parent)] * local;
    }
    return world;
}

std::vector<glm::mat4> FileAnimation::object_models(double t) const {
    const std::vector<glm::mat4> world = node_worlds(t);
    std::vector<glm::mat4> out(graph_->object_node.size(), glm::mat4(1.0f));
    for (std::size_t k = 0; k < out.size(); ++k) {
        const auto node = static_cast<std::size_t>(graph_->object_node[k]);
        if (graph_->object_node[k] >= 0) out[k] = world[node] * rest_inverse_[node];
    }
    return out;
}

mesh::FileCamera FileAnimation::camera(const mesh::FileCamera& c, double t) const {
    if (c.node < 0 || static_cast<std::size_t>(c.node) >= graph_->nodes.size()) return c;
    // The node's motion from its rest pose, applied to the camera's rest pose in the world (as
    // objects move): importers differ in what they leave in the camera's own fields (3DS and
    // glTF also copy the node's translation there), not in where the rest pose puts it.
    const auto n = static_cast<std::size_t>(c.node);
    const glm::mat4 w = node_worlds(t)[n] * rest_inverse_[n];
    mesh::FileCamera out = c;
    out.eye = glm::vec3(w * glm::vec4(c.eye, 1.0f));
    const glm::mat3 r(w);
    const glm::vec3 d = r * c.direction, u = r * c.up;
    if (glm::length(d) > 1e-12f && glm::length(u) > 1e-12f)
        out.direction = glm::normalize(d), out.up = glm::normalize(u);
    return out;
}

std::size_t find_animation(const mesh::TriangleMesh& mesh, const std::string& which) {
    if (!mesh.nodes || mesh.nodes->animations.empty())
        throw InputError("--animation " + which + ": the mesh file has no animation");
    const auto& all = mesh.nodes->animations;
    for (std::size_t i = 0; i < all.size(); ++i)
        if (all[i].name == which) return i;
    if (!which.empty() && which.size() < 10 &&
        std::all_of(which.begin(), which.end(), [](unsigned char c) { return std::isdigit(c); })) {
        const std::size_t k = std::stoul(which);
        if (k < all.size()) return k;
    }
    std::string list;
    for (std::size_t i = 0; i < all.size(); ++i)
        list += (i ? ", " : "") + describe_animation(all[i], i);
    throw InputError("--animation " + which +
                     ": the mesh file has no such animation (its animations: " + list + ")");
}

std::string describe_animation(const mesh::NodeAnimation& a, std::size_t index) {
    return fmt::format("{} '{}' {:.2f} {}, {} nodes", index, a.name, a.duration,
                       a.in_frames ? "frames" : "s", a.channels.size());
}

}  // namespace depict::scene
