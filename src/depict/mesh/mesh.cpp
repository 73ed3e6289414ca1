#include "depict/mesh/mesh.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_inverse.hpp>
#include <unordered_map>

#include "depict/core/error.h"

namespace depict::mesh {

float Bounds::diagonal() const { return glm::length(max - min); }

const Material* TriangleMesh::material_of(std::size_t object) const {
    if (!materials || object >= object_material.size()) return nullptr;
    const std::uint32_t m = object_material[object];
    return m < materials->materials.size() ? &materials->materials[m] : nullptr;
}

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
    std::vector<std::uint32_t> source;  // the first old vertex of each new one
    std::vector<glm::vec3> positions;
    std::vector<std::uint32_t> objects;
    std::vector<float> attribute;
    const bool has_objects = mesh.vertex_object.size() == mesh.positions.size();
    const bool has_attribute = mesh.attribute.size() == mesh.positions.size();
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
        const glm::vec3& p = mesh.positions[i];
        std::uint32_t obj = has_objects ? mesh.vertex_object[i] : 0;
        Key k{obj, {float_bits(p.x), float_bits(p.y), float_bits(p.z)}};
        auto [it, inserted] = index.try_emplace(k, static_cast<std::uint32_t>(positions.size()));
        if (inserted) {
            source.push_back(static_cast<std::uint32_t>(i));
            positions.push_back(p);
            objects.push_back(obj);
            if (has_attribute) attribute.push_back(mesh.attribute[i]);
        }
        remap[i] = it->second;
    }
    std::vector<glm::uvec3> tris;
    tris.reserve(mesh.triangles.size());
    const bool has_uvs = mesh.corner_uvs.size() == 3 * mesh.triangles.size();
    std::vector<glm::vec2> uvs;
    for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
        const auto& t = mesh.triangles[f];
        glm::uvec3 r(remap[t[0]], remap[t[1]], remap[t[2]]);
        if (r[0] == r[1] || r[1] == r[2] || r[0] == r[2]) continue;
        glm::vec3 n =
            glm::cross(positions[r[1]] - positions[r[0]], positions[r[2]] - positions[r[0]]);
        if (!(glm::dot(n, n) > 0.0f)) continue;
        tris.push_back(r);
        if (has_uvs) uvs.insert(uvs.end(), &mesh.corner_uvs[3 * f], &mesh.corner_uvs[3 * f] + 3);
    }
    mesh.corner_uvs = std::move(uvs);
    std::size_t dropped = mesh.triangles.size() - tris.size();
    mesh.positions = std::move(positions);
    mesh.vertex_object = std::move(objects);
    mesh.attribute = std::move(attribute);
    mesh.triangles = std::move(tris);
    mesh.normals.clear();
    if (mesh.deformation)  // a merged vertex deforms as the first of its copies
        mesh.deformation =
            std::make_shared<Deformation>(mesh.deformation->remapped(source, mesh.positions));
    return dropped;
}

Deformation Deformation::remapped(const std::vector<std::uint32_t>& source,
                                  const std::vector<glm::vec3>& positions) const {
    Deformation d;
    d.bone_node = bone_node;
    d.bone_offset = bone_offset;
    d.base = positions;
    auto take = [&](const auto& from, auto& to, auto none) {
        if (from.empty()) return;
        to.resize(source.size(), none);
        for (std::size_t i = 0; i < source.size(); ++i)
            if (source[i] != kNoVertex && source[i] < from.size()) to[i] = from[source[i]];
    };
    take(joints, d.joints, glm::uvec4(0));
    take(weights, d.weights, glm::vec4(0.0f));
    for (const Target& t : targets) {
        Target n{t.object, t.index, t.weight, {}};
        take(t.delta, n.delta, glm::vec3(0.0f));
        d.targets.push_back(std::move(n));
    }
    return d;
}

namespace {
struct DisjointSets {
    std::vector<std::uint32_t> parent;
    explicit DisjointSets(std::size_t n) : parent(n) {
        for (std::size_t i = 0; i < n; ++i) parent[i] = static_cast<std::uint32_t>(i);
    }
    std::uint32_t find(std::uint32_t x) {
        while (parent[x] != x) x = parent[x] = parent[parent[x]];
        return x;
    }
    void join(std::uint32_t a, std::uint32_t b) { parent[find(a)] = find(b); }
};
}  // namespace

std::size_t split_creases(TriangleMesh& mesh, float angle_deg) {
    const float cos_limit = std::cos(angle_deg * 3.14159265358979f / 180.0f);
    const std::size_t nv = mesh.positions.size(), nt = mesh.triangles.size();
    std::vector<glm::vec3> face_n(nt);
    for (std::size_t t = 0; t < nt; ++t) {
        const auto& tri = mesh.triangles[t];
        glm::vec3 n = glm::cross(mesh.positions[tri[1]] - mesh.positions[tri[0]],
                                 mesh.positions[tri[2]] - mesh.positions[tri[0]]);
        float len = glm::length(n);
        face_n[t] = len > 0.0f ? n / len : glm::vec3(0.0f);
    }
    // Triangles around each vertex (CSR layout).
    std::vector<std::uint32_t> start(nv + 1, 0), around(3 * nt);
    for (const auto& tri : mesh.triangles)
        for (int k = 0; k < 3; ++k) ++start[tri[k] + 1];
    for (std::size_t v = 0; v < nv; ++v) start[v + 1] += start[v];
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (std::size_t t = 0; t < nt; ++t)
        for (int k = 0; k < 3; ++k)
            around[fill[mesh.triangles[t][k]]++] = static_cast<std::uint32_t>(t);

    std::size_t added = 0;
    const bool has_objects = mesh.vertex_object.size() == nv;
    const bool has_attribute = mesh.attribute.size() == nv;
    std::vector<std::uint32_t> copied;  // the vertex each added one copies
    for (std::size_t v = 0; v < nv; ++v) {
        const std::uint32_t b = start[v], e = start[v + 1];
        if (e - b < 2) continue;
        DisjointSets sets(e - b);
        // Two triangles around v that share a second vertex share an edge: smooth across it
        // when their faces meet at less than the crease angle.
        for (std::uint32_t i = b; i < e; ++i)
            for (std::uint32_t j = i + 1; j < e; ++j) {
                const auto& ti = mesh.triangles[around[i]];
                const auto& tj = mesh.triangles[around[j]];
                bool shared = false;
                for (int a = 0; a < 3; ++a)
                    for (int c = 0; c < 3; ++c) shared = shared || (ti[a] != v && ti[a] == tj[c]);
                if (shared && glm::dot(face_n[around[i]], face_n[around[j]]) >= cos_limit)
                    sets.join(i - b, j - b);
            }
        // The group of the first triangle keeps v; every other group gets a copy.
        std::vector<std::int64_t> copy_of(e - b, -1);
        const std::uint32_t keep = sets.find(0);
        for (std::uint32_t i = b; i < e; ++i) {
            std::uint32_t root = sets.find(i - b);
            if (root == keep) continue;
            if (copy_of[root] < 0) {
                copy_of[root] = static_cast<std::int64_t>(mesh.positions.size());
                copied.push_back(static_cast<std::uint32_t>(v));
                mesh.positions.push_back(mesh.positions[v]);
                if (has_objects) mesh.vertex_object.push_back(mesh.vertex_object[v]);
                if (has_attribute) mesh.attribute.push_back(mesh.attribute[v]);
                ++added;
            }
            auto& tri = mesh.triangles[around[i]];
            for (int k = 0; k < 3; ++k)
                if (tri[k] == v) tri[k] = static_cast<std::uint32_t>(copy_of[root]);
        }
    }
    mesh.normals.clear();
    if (mesh.deformation && added > 0) {  // a copy deforms as the vertex it copies
        std::vector<std::uint32_t> source(nv);
        for (std::size_t v = 0; v < nv; ++v) source[v] = static_cast<std::uint32_t>(v);
        source.insert(source.end(), copied.begin(), copied.end());
        mesh.deformation =
            std::make_shared<Deformation>(mesh.deformation->remapped(source, mesh.positions));
    }
    return added;
}

std::vector<TriangleMesh> split_by_object(const TriangleMesh& mesh) {
    std::size_t objects = std::max<std::size_t>(1, mesh.object_names.size());
    std::vector<TriangleMesh> out(objects);
    std::vector<std::uint32_t> local(mesh.positions.size(), UINT32_MAX);
    auto object_of = [&](std::uint32_t v) {
        return v < mesh.vertex_object.size() ? mesh.vertex_object[v] : 0u;
    };
    const bool has_uvs = mesh.corner_uvs.size() == 3 * mesh.triangles.size();
    for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
        const auto& tri = mesh.triangles[f];
        std::uint32_t o =
            std::min<std::uint32_t>(object_of(tri[0]), static_cast<std::uint32_t>(objects - 1));
        TriangleMesh& m = out[o];
        if (has_uvs)
            m.corner_uvs.insert(m.corner_uvs.end(), &mesh.corner_uvs[3 * f],
                                &mesh.corner_uvs[3 * f] + 3);
        glm::uvec3 t;
        for (int k = 0; k < 3; ++k) {
            if (local[tri[k]] == UINT32_MAX) {
                local[tri[k]] = static_cast<std::uint32_t>(m.positions.size());
                m.positions.push_back(mesh.positions[tri[k]]);
                if (tri[k] < mesh.normals.size()) m.normals.push_back(mesh.normals[tri[k]]);
                m.vertex_object.push_back(0);
            }
            t[k] = local[tri[k]];
        }
        m.triangles.push_back(t);
    }
    for (std::size_t o = 0; o < objects; ++o) {
        out[o].object_names = {o < mesh.object_names.size() ? mesh.object_names[o] : "object"};
        if (mesh.materials) {
            out[o].materials = mesh.materials;
            out[o].object_material = {o < mesh.object_material.size() ? mesh.object_material[o]
                                                                      : kNoMaterial};
        }
    }
    return out;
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

namespace {
// The materials of `mesh` followed by those of `other` (whose objects keep theirs).
void append_materials(TriangleMesh& mesh, const TriangleMesh& other, std::size_t objects_before) {
    if (!mesh.materials && !other.materials) return;
    auto set = std::make_shared<MaterialSet>();
    if (mesh.materials) *set = *mesh.materials;
    const auto material_base = static_cast<std::uint32_t>(set->materials.size());
    const auto texture_base = static_cast<int>(set->textures.size());
    if (other.materials) {
        for (Material m : other.materials->materials) {
            if (m.texture >= 0) m.texture += texture_base;
            set->materials.push_back(std::move(m));
        }
        set->textures.insert(set->textures.end(), other.materials->textures.begin(),
                             other.materials->textures.end());
    }
    mesh.object_material.resize(objects_before, kNoMaterial);
    const std::size_t added = std::max<std::size_t>(1, other.object_names.size());
    for (std::size_t k = 0; k < added; ++k) {
        const std::uint32_t m =
            k < other.object_material.size() ? other.object_material[k] : kNoMaterial;
        mesh.object_material.push_back(m == kNoMaterial ? kNoMaterial : material_base + m);
    }
    mesh.materials = std::move(set);
}
}  // namespace

void append(TriangleMesh& mesh, const TriangleMesh& other) {
    auto base = static_cast<std::uint32_t>(mesh.positions.size());
    auto obj_base = static_cast<std::uint32_t>(mesh.object_names.size());
    append_materials(mesh, other, obj_base);
    const bool uvs_here =
        mesh.corner_uvs.size() == 3 * mesh.triangles.size() && !mesh.corner_uvs.empty();
    const bool uvs_there =
        other.corner_uvs.size() == 3 * other.triangles.size() && !other.corner_uvs.empty();
    if (uvs_here || uvs_there) {
        mesh.corner_uvs.resize(3 * mesh.triangles.size(), glm::vec2(0.0f));
        if (uvs_there)
            mesh.corner_uvs.insert(mesh.corner_uvs.end(), other.corner_uvs.begin(),
                                   other.corner_uvs.end());
        else
            mesh.corner_uvs.resize(mesh.corner_uvs.size() + 3 * other.triangles.size(),
                                   glm::vec2(0.0f));
    }
    mesh.positions.insert(mesh.positions.end(), other.positions.begin(), other.positions.end());
    mesh.normals.insert(mesh.normals.end(), other.normals.begin(), other.normals.end());
    for (const auto& t : other.triangles) mesh.triangles.push_back(t + glm::uvec3(base));
    if (!other.attribute.empty() || !mesh.attribute.empty()) {
        mesh.attribute.resize(base, 0.0f);
        for (std::size_t i = 0; i < other.positions.size(); ++i)
            mesh.attribute.push_back(i < other.attribute.size() ? other.attribute[i] : 0.0f);
    }
    for (std::size_t i = 0; i < other.positions.size(); ++i)
        mesh.vertex_object.push_back(obj_base +
                                     (i < other.vertex_object.size() ? other.vertex_object[i] : 0));
    if (other.object_names.empty()) mesh.object_names.push_back("object");
    mesh.object_names.insert(mesh.object_names.end(), other.object_names.begin(),
                             other.object_names.end());
    // The first mesh's nodes and animations stay, its objects on their nodes; the appended
    // objects are on none (the other mesh's animations are not merged).
    if (mesh.nodes) {
        auto g = std::make_shared<NodeGraph>(*mesh.nodes);
        g->object_node.resize(mesh.object_names.size(), -1);
        mesh.nodes = std::move(g);
    }
    // Likewise its deformation (the appended vertices do not deform); the other's is dropped.
    if (mesh.deformation) {
        std::vector<std::uint32_t> source(mesh.positions.size(), Deformation::kNoVertex);
        for (std::uint32_t v = 0; v < base; ++v) source[v] = v;
        mesh.deformation =
            std::make_shared<Deformation>(mesh.deformation->remapped(source, mesh.positions));
    }
}

std::vector<Bounds> object_bounds(const TriangleMesh& mesh) {
    const std::size_t n = std::max<std::size_t>(1, mesh.object_count());
    std::vector<Bounds> out(n);
    std::vector<bool> seen(n, false);
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
        const std::size_t k =
            std::min<std::size_t>(i < mesh.vertex_object.size() ? mesh.vertex_object[i] : 0, n - 1);
        const glm::vec3 p = mesh.positions[i];
        if (!seen[k]) {
            out[k].min = out[k].max = p;
            seen[k] = true;
        }
        out[k].min = glm::min(out[k].min, p);
        out[k].max = glm::max(out[k].max, p);
    }
    return out;
}

TriangleMesh posed(const TriangleMesh& mesh, const std::vector<glm::mat4>& models) {
    TriangleMesh out = mesh;
    out.deformation = nullptr;  // a pose of it: its vertices are no longer the rest's
    std::vector<glm::mat3> normal_matrices;
    for (const auto& m : models) normal_matrices.push_back(glm::inverseTranspose(glm::mat3(m)));
    for (std::size_t i = 0; i < out.positions.size(); ++i) {
        const std::size_t k = i < mesh.vertex_object.size() ? mesh.vertex_object[i] : 0;
        if (k >= models.size()) continue;
        out.positions[i] = glm::vec3(models[k] * glm::vec4(mesh.positions[i], 1.0f));
        if (i < out.normals.size()) {
            const glm::vec3 n = normal_matrices[k] * mesh.normals[i];
            const float len = glm::length(n);
            if (len > 0.0f) out.normals[i] = n / len;
        }
    }
    return out;
}

}  // namespace depict::mesh
