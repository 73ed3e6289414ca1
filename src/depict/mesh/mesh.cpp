#include "depict/mesh/mesh.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <unordered_map>

#include "depict/core/error.h"

namespace depict::mesh {

float Bounds::diagonal() const { return glm::length(max - min); }

Bounds TriangleMesh::bounds() const {
    Bounds b;
    if (positions.empty()) return b;
    b.min = b.max = positions.front();
    for (const auto& p : positions) {
        b.min = glm::min(b.min, p);
        b.max = glm::max(b.max, p);
    }
    return b;
}

float TriangleMesh::bounding_radius() const {
    glm::vec3 c = bounds().center();
    float r2 = 0.0f;
    for (const auto& p : positions) {
        glm::vec3 d = p - c;
        r2 = std::max(r2, glm::dot(d, d));
    }
    return std::sqrt(r2);
}

void compute_vertex_normals(TriangleMesh& mesh) {
    std::vector<glm::dvec3> acc(mesh.positions.size(), glm::dvec3(0.0));
    for (const auto& t : mesh.triangles) {
        glm::dvec3 p[3] = {mesh.positions[t[0]], mesh.positions[t[1]], mesh.positions[t[2]]};
        glm::dvec3 n = glm::cross(p[1] - p[0], p[2] - p[0]);
        double len = glm::length(n);
        if (!(len > 0.0)) continue;
        n /= len;
        for (int k = 0; k < 3; ++k) {
            glm::dvec3 e1 = p[(k + 1) % 3] - p[k], e2 = p[(k + 2) % 3] - p[k];
            double l1 = glm::length(e1), l2 = glm::length(e2);
            if (!(l1 > 0.0 && l2 > 0.0)) continue;
            double c = std::clamp(glm::dot(e1, e2) / (l1 * l2), -1.0, 1.0);
            acc[t[k]] += std::acos(c) * n;
        }
    }
    mesh.normals.resize(mesh.positions.size());
    for (std::size_t i = 0; i < acc.size(); ++i) {
        double len = glm::length(acc[i]);
        mesh.normals[i] = len > 0.0 ? glm::vec3(acc[i] / len) : glm::vec3(0.0f, 0.0f, 1.0f);
    }
}

namespace {
struct Key {
    std::uint32_t object;
    std::uint32_t bits[3];
    bool operator==(const Key& o) const {
        return object == o.object && bits[0] == o.bits[0] && bits[1] == o.bits[1] &&
               bits[2] == o.bits[2];
    }
};
struct KeyHash {
    std::size_t operator()(const Key& k) const {
        std::size_t h = k.object * 0x9E3779B97F4A7C15ULL;
        for (auto b : k.bits) h = (h ^ b) * 0x100000001B3ULL;
        return h;
    }
};
std::uint32_t float_bits(float f) {
    if (f == 0.0f) f = 0.0f;  // -0 and +0 weld
    std::uint32_t u;
    std::memcpy(&u, &f, sizeof u);
    return u;
}
}  // namespace

std::size_t weld(TriangleMesh& mesh) {
    std::unordered_map<Key, std::uint32_t, KeyHash> index;
    index.reserve(mesh.positions.size());
    std::vector<std::uint32_t> remap(mesh.positions.size());
    std::vector<glm::vec3> positions;
    std::vector<std::uint32_t> objects;
    const bool has_objects = mesh.vertex_object.size() == mesh.positions.size();
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
        const glm::vec3& p = mesh.positions[i];
        std::uint32_t obj = has_objects ? mesh.vertex_object[i] : 0;
        Key k{obj, {float_bits(p.x), float_bits(p.y), float_bits(p.z)}};
        auto [it, inserted] = index.try_emplace(k, static_cast<std::uint32_t>(positions.size()));
        if (inserted) {
            positions.push_back(p);
            objects.push_back(obj);
        }
        remap[i] = it->second;
    }
    std::vector<glm::uvec3> tris;
    tris.reserve(mesh.triangles.size());
    for (const auto& t : mesh.triangles) {
        glm::uvec3 r(remap[t[0]], remap[t[1]], remap[t[2]]);
        if (r[0] == r[1] || r[1] == r[2] || r[0] == r[2]) continue;
        glm::vec3 n = glm::cross(positions[r[1]] - positions[r[0]], positions[r[2]] - positions[r[0]]);
        if (!(glm::dot(n, n) > 0.0f)) continue;
        tris.push_back(r);
    }
    std::size_t dropped = mesh.triangles.size() - tris.size();
    mesh.positions = std::move(positions);
    mesh.vertex_object = std::move(objects);
    mesh.triangles = std::move(tris);
    mesh.normals.clear();
    return dropped;
}

void validate(const TriangleMesh& mesh, const std::string& source) {
    if (mesh.positions.empty() || mesh.triangles.empty())
        throw InputError(source, 0, "empty mesh: no triangles");
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
        const auto& p = mesh.positions[i];
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
            throw InputError(source, 0,
                             "vertex " + std::to_string(i) + " has a non-finite coordinate");
    }
    bool any_area = false;
    for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
        const auto& t = mesh.triangles[i];
        for (int k = 0; k < 3; ++k)
            if (t[k] >= mesh.positions.size())
                throw InputError(source, 0,
                                 "triangle " + std::to_string(i) + " refers to vertex " +
                                     std::to_string(t[k]) + " of " +
                                     std::to_string(mesh.positions.size()));
        glm::vec3 n = glm::cross(mesh.positions[t[1]] - mesh.positions[t[0]],
                                 mesh.positions[t[2]] - mesh.positions[t[0]]);
        any_area = any_area || glm::dot(n, n) > 0.0f;
    }
    if (!any_area) throw InputError(source, 0, "degenerate mesh: every triangle has zero area");
    if (!(mesh.bounds().diagonal() > 0.0f))
        throw InputError(source, 0, "degenerate mesh: all vertices coincide");
}

void append(TriangleMesh& mesh, const TriangleMesh& other) {
    auto base = static_cast<std::uint32_t>(mesh.positions.size());
    auto obj_base = static_cast<std::uint32_t>(mesh.object_names.size());
    mesh.positions.insert(mesh.positions.end(), other.positions.begin(), other.positions.end());
    mesh.normals.insert(mesh.normals.end(), other.normals.begin(), other.normals.end());
    for (const auto& t : other.triangles) mesh.triangles.push_back(t + glm::uvec3(base));
    for (std::size_t i = 0; i < other.positions.size(); ++i)
        mesh.vertex_object.push_back(
            obj_base + (i < other.vertex_object.size() ? other.vertex_object[i] : 0));
    if (other.object_names.empty()) mesh.object_names.push_back("object");
    mesh.object_names.insert(mesh.object_names.end(), other.object_names.begin(),
                             other.object_names.end());
}

}  // namespace depict::mesh
