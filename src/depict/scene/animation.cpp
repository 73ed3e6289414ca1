#include "depict/scene/animation.h"

#include <fmt/format.h>

#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "depict/core/check.h"
#include "depict/core/error.h"
#include "depict/core/parallel.h"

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
                             double fps, double start,
                             std::shared_ptr<const mesh::TriangleMesh> deforming)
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
    // What deforms: the objects with a skinned vertex or a target (a deformation that no longer
    // matches its mesh's vertices is left out, as a rigid mesh).
    const mesh::Deformation* d = deforming ? deforming->deformation.get() : nullptr;
    const std::size_t n = deforming ? deforming->positions.size() : 0;
    if (!d || d->base.size() != n || (d->skinned() && d->joints.size() != n) ||
        deforming->normals.size() != n || deforming->vertex_object.size() != n)
        return;
    for (const int b : d->bone_node)
        if (b < 0 || static_cast<std::size_t>(b) >= graph_->nodes.size()) return;
    if (d->bone_offset.size() != d->bone_node.size() || d->weights.size() != d->joints.size())
        return;
    for (const auto& j : d->joints)
        for (int k = 0; k < 4; ++k)
            if (j[k] >= d->bone_node.size()) return;
    const std::size_t objects = graph_->object_node.size();
    object_deforms_.assign(objects, 0);
    object_vertices_.assign(objects, {});
    for (std::uint32_t v = 0; v < n; ++v) {
        const std::uint32_t o = deforming->vertex_object[v];
        if (o >= objects) return;
        object_vertices_[o].push_back(v);
        if (d->skinned() && glm::dot(d->weights[v], glm::vec4(1.0f)) > 0.0f) object_deforms_[o] = 1;
    }
    for (const auto& t : d->targets) {
        if (t.object >= objects || t.delta.size() != n) return;
        object_deforms_[t.object] = 1;
        std::vector<std::uint32_t> moved;
        for (std::uint32_t v = 0; v < n; ++v)
            if (t.delta[v] != glm::vec3(0.0f)) moved.push_back(v);
        target_vertices_.push_back(std::move(moved));
    }
    deforming_ = std::move(deforming);
}

std::shared_ptr<const FileAnimation> FileAnimation::deforming(
    const mesh::TriangleMesh& mesh) const {
    auto out = std::make_shared<FileAnimation>(
        graph_, index_, fps_, start_,
        mesh.deformation ? std::make_shared<mesh::TriangleMesh>(mesh) : nullptr);
    return out;
}

float FileAnimation::morph_weight(std::size_t object, std::uint32_t index, float rest,
                                  double t) const {
    const int node = object < graph_->object_node.size() ? graph_->object_node[object] : -1;
    for (const auto& k : animation().morphs) {
        if (k.node != node || index >= k.targets || k.times.empty()) continue;
        if (t <= k.times.front()) return k.weights[index];
        if (t >= k.times.back()) return k.weights[(k.times.size() - 1) * k.targets + index];
        const auto i = static_cast<std::size_t>(
            std::upper_bound(k.times.begin(), k.times.end(), t) - k.times.begin());
        const double a = (t - k.times[i - 1]) / (k.times[i] - k.times[i - 1]);
        const float w0 = k.weights[(i - 1) * k.targets + index];
        const float w1 = k.weights[i * k.targets + index];
        return w0 + static_cast<float>(a) * (w1 - w0);
    }
    return rest;
}

std::shared_ptr<const DeformedPose> FileAnimation::deformed(double t) const {
    if (!deforming_) return nullptr;
    const std::lock_guard lock(cache_mutex_);
    if (!cached_ || cached_t_ != t) {
        cached_ = compute(t);
        cached_t_ = t;
    }
    return cached_;
}

std::shared_ptr<const DeformedPose> FileAnimation::compute(double t) const {
    const mesh::TriangleMesh& m = *deforming_;
    const mesh::Deformation& d = *m.deformation;
    const std::size_t n = m.positions.size();
    auto pose = std::make_shared<DeformedPose>();
    std::vector<glm::vec3>& p = pose->world;
    p = d.base;
    std::vector<glm::vec3> normals = m.normals;
    // Morph targets, in the stored (rest) space; normals recomputed where they moved vertices.
    bool morphed = false;
    for (std::size_t k = 0; k < d.targets.size(); ++k) {
        const auto& target = d.targets[k];
        const float w = morph_weight(target.object, target.index, target.weight, t);
        if (w == 0.0f) continue;
        morphed = true;
        for (const std::uint32_t v : target_vertices_[k]) p[v] += w * target.delta[v];
    }
    if (morphed) {
        mesh::TriangleMesh shape;
        shape.positions = p;
        shape.triangles = m.triangles;
        shape.normals.assign(n, glm::vec3(0.0f, 0.0f, 1.0f));
        mesh::compute_vertex_normals(shape);
        normals = std::move(shape.normals);
    }
    // Skinning by the bones' nodes at t; a deforming object's unskinned vertices follow its node.
    const std::vector<glm::mat4> worlds = node_worlds(t);
    std::vector<glm::mat4> bones(d.bone_node.size());
    std::vector<glm::mat3> bone_normals(bones.size());
    for (std::size_t b = 0; b < bones.size(); ++b) {
        bones[b] = worlds[static_cast<std::size_t>(d.bone_node[b])] * d.bone_offset[b];
        bone_normals[b] = glm::inverseTranspose(glm::mat3(bones[b]));
    }
    const std::vector<glm::mat4> rigid = rigid_models(worlds);
    std::vector<glm::mat3> rigid_normals;
    for (const auto& r : rigid) rigid_normals.push_back(glm::inverseTranspose(glm::mat3(r)));
    parallel_for(
        0, n,
        [&](std::size_t v) {
            const std::uint32_t o = m.vertex_object[v];
            if (!object_deforms_[o]) return;
            const glm::vec4 w = d.skinned() ? d.weights[v] : glm::vec4(0.0f);
            if (w.x + w.y + w.z + w.w > 0.0f) {
                const glm::uvec4 j = d.joints[v];
                const glm::vec4 q(p[v], 1.0f);
                glm::vec3 at(0.0f), nn(0.0f);
                for (int k = 0; k < 4; ++k) {
                    if (w[k] == 0.0f) continue;
                    at += w[k] * glm::vec3(bones[j[k]] * q);
                    nn += w[k] * (bone_normals[j[k]] * normals[v]);
                }
                p[v] = at;
                normals[v] = glm::length(nn) > 0.0f ? glm::normalize(nn) : normals[v];
            } else if (o < rigid.size()) {
                p[v] = glm::vec3(rigid[o] * glm::vec4(p[v], 1.0f));
                normals[v] = glm::normalize(rigid_normals[o] * normals[v]);
            }
        },
        4096);
    // Each deforming object's similarity (Umeyama's least squares, with scale) from its rest to
    // its pose, from one pass of sums (centroids, cross-covariance, spread), and its vertices in
    // that frame.
    const std::size_t objects = object_deforms_.size();
    pose->fits.assign(objects, glm::mat4(1.0f));
    pose->deforms = object_deforms_;
    pose->local = d.base;
    pose->local_normals = m.normals;
    for (std::size_t o = 0; o < objects; ++o) {
        if (!object_deforms_[o]) continue;
        const auto& vs = object_vertices_[o];
        if (vs.empty()) continue;
        Eigen::Vector3d mb = Eigen::Vector3d::Zero(), md = Eigen::Vector3d::Zero();
        Eigen::Matrix3d cross = Eigen::Matrix3d::Zero();
        double spread = 0.0;
        for (const std::uint32_t v : vs) {
            const Eigen::Vector3d b(d.base[v].x, d.base[v].y, d.base[v].z);
            const Eigen::Vector3d q(p[v].x, p[v].y, p[v].z);
            mb += b, md += q;
            cross.noalias() += q * b.transpose();
            spread += b.squaredNorm();
        }
        const double count = static_cast<double>(vs.size());
        mb /= count, md /= count;
        cross = cross / count - md * mb.transpose();
        spread = spread / count - mb.squaredNorm();
        Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
        double scale = 1.0;
        if (vs.size() >= 3 && spread > 1e-20) {
            const Eigen::JacobiSVD<Eigen::Matrix3d> svd(cross,
                                                        Eigen::ComputeFullU | Eigen::ComputeFullV);
            Eigen::Vector3d sign(1.0, 1.0, 1.0);
            if (svd.matrixU().determinant() * svd.matrixV().determinant() < 0.0) sign(2) = -1.0;
            r = svd.matrixU() * sign.asDiagonal() * svd.matrixV().transpose();
            scale = svd.singularValues().dot(sign) / spread;
            if (!(scale > 1e-9) || !std::isfinite(scale)) r.setIdentity(), scale = 1.0;
        }
        const Eigen::Vector3d shift = md - scale * r * mb;
        glm::mat4 fit(1.0f);
        for (int i = 0; i < 3; ++i) {
            for (int j = 0; j < 3; ++j) fit[j][i] = static_cast<float>(scale * r(i, j));
            fit[3][i] = static_cast<float>(shift(i));
        }
        pose->fits[o] = fit;
        const glm::mat4 back = glm::inverse(fit);
        const glm::mat3 turn = glm::mat3(back);
        parallel_for(
            0, vs.size(),
            [&](std::size_t i) {
                const std::uint32_t v = vs[i];
                pose->local[v] = glm::vec3(back * glm::vec4(p[v], 1.0f));
                const glm::vec3 nl = turn * normals[v];
                pose->local_normals[v] = glm::length(nl) > 0.0f ? glm::normalize(nl) : normals[v];
            },
            4096);
    }
    return pose;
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
    std::vector<glm::mat4> out = rigid_models(node_worlds(t));
    if (const auto pose = deformed(t))
        for (std::size_t k = 0; k < out.size() && k < pose->fits.size(); ++k)
            if (pose->deforms[k]) out[k] = pose->fits[k];
    return out;
}

std::vector<glm::mat4> FileAnimation::rigid_models(const std::vector<glm::mat4>& world) const {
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
