#include "depict/mesh/procedural.h"

#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>
#include <vector>

#include "depict/core/error.h"
#include "depict/core/rng.h"

namespace depict::mesh {
namespace {
constexpr float kPi = std::numbers::pi_v<float>;

TriangleMesh single_object(const char* name) {
    TriangleMesh m;
    m.object_names = {name};
    return m;
}
void finish_single(TriangleMesh& m) { m.vertex_object.assign(m.positions.size(), 0); }

// Value noise on an integer lattice with smooth interpolation; lattice values from a seeded
// table so terrains are the same on every platform.
struct ValueNoise {
    static constexpr int kSize = 256;
    std::vector<float> table;
    std::vector<int> perm;
    explicit ValueNoise(std::uint64_t seed) : table(kSize), perm(2 * kSize) {
        Rng rng(seed);
        for (auto& v : table) v = static_cast<float>(rng.uniform());
        std::vector<int> p(kSize);
        for (int i = 0; i < kSize; ++i) p[static_cast<std::size_t>(i)] = i;
        for (int i = kSize - 1; i > 0; --i)
            std::swap(p[static_cast<std::size_t>(i)],
                      p[rng.below(static_cast<std::uint32_t>(i + 1))]);
        for (int i = 0; i < 2 * kSize; ++i)
            perm[static_cast<std::size_t>(i)] = p[static_cast<std::size_t>(i % kSize)];
    }
    float lattice(int x, int y) const {
        return table[static_cast<std::size_t>(
            perm[static_cast<std::size_t>(perm[static_cast<std::size_t>(x & 255)] + (y & 255))])];
    }
    float operator()(float x, float y) const {
        int xi = static_cast<int>(std::floor(x)), yi = static_cast<int>(std::floor(y));
        float fx = x - static_cast<float>(xi), fy = y - static_cast<float>(yi);
        float sx = fx * fx * (3 - 2 * fx), sy = fy * fy * (3 - 2 * fy);
        float a = lattice(xi, yi), b = lattice(xi + 1, yi);
        float c = lattice(xi, yi + 1), d = lattice(xi + 1, yi + 1);
        return (a + (b - a) * sx) + ((c + (d - c) * sx) - (a + (b - a) * sx)) * sy;
    }
};
}  // namespace

TriangleMesh make_sphere(float radius, int rings, int segments) {
    if (rings < 2 || segments < 3 || !(radius > 0.0f))
        throw InputError("sphere: needs rings >= 2, segments >= 3, radius > 0");
    TriangleMesh m = single_object("sphere");
    m.positions.emplace_back(0.0f, radius, 0.0f);
    for (int i = 1; i < rings; ++i) {
        float theta = kPi * static_cast<float>(i) / static_cast<float>(rings);
        for (int j = 0; j < segments; ++j) {
            float phi = 2 * kPi * static_cast<float>(j) / static_cast<float>(segments);
            m.positions.emplace_back(radius * std::sin(theta) * std::cos(phi),
                                     radius * std::cos(theta),
                                     -radius * std::sin(theta) * std::sin(phi));
        }
    }
    m.positions.emplace_back(0.0f, -radius, 0.0f);
    auto ring = [&](int i, int j) {
        return static_cast<unsigned>(1 + (i - 1) * segments + (j % segments));
    };
    auto south = static_cast<unsigned>(m.positions.size() - 1);
    for (int j = 0; j < segments; ++j) m.triangles.emplace_back(0u, ring(1, j), ring(1, j + 1));
    for (int i = 1; i < rings - 1; ++i)
        for (int j = 0; j < segments; ++j) {
            m.triangles.emplace_back(ring(i, j), ring(i + 1, j), ring(i + 1, j + 1));
            m.triangles.emplace_back(ring(i, j), ring(i + 1, j + 1), ring(i, j + 1));
        }
    for (int j = 0; j < segments; ++j)
        m.triangles.emplace_back(ring(rings - 1, j), south, ring(rings - 1, j + 1));
    finish_single(m);
    // Exact normals of the sphere, not the tessellation's.
    for (const auto& p : m.positions) m.normals.push_back(glm::normalize(p));
    return m;
}

TriangleMesh make_torus(float R, float r, int ring_segments, int tube_segments) {
    if (ring_segments < 3 || tube_segments < 3 || !(r > 0.0f) || !(R > r))
        throw InputError("torus: needs R > r > 0 and at least 3 segments each way");
    TriangleMesh m = single_object("torus");
    for (int i = 0; i < ring_segments; ++i) {
        float u = 2 * kPi * static_cast<float>(i) / static_cast<float>(ring_segments);
        for (int j = 0; j < tube_segments; ++j) {
            float v = 2 * kPi * static_cast<float>(j) / static_cast<float>(tube_segments);
            glm::vec3 n(std::cos(v) * std::cos(u), std::sin(v), -std::cos(v) * std::sin(u));
            glm::vec3 c(R * std::cos(u), 0.0f, -R * std::sin(u));
            m.positions.push_back(c + r * n);
            m.normals.push_back(n);
        }
    }
    auto at = [&](int i, int j) {
        return static_cast<unsigned>((i % ring_segments) * tube_segments + (j % tube_segments));
    };
    for (int i = 0; i < ring_segments; ++i)
        for (int j = 0; j < tube_segments; ++j) {
            m.triangles.emplace_back(at(i, j), at(i + 1, j), at(i + 1, j + 1));
            m.triangles.emplace_back(at(i, j), at(i + 1, j + 1), at(i, j + 1));
        }
    finish_single(m);
    return m;
}

TriangleMesh make_terrain(int cells, std::uint64_t seed, float height) {
    if (cells < 1 || cells > 4096) throw InputError("terrain: cells must be in [1, 4096]");
    TriangleMesh m = single_object("terrain");
    ValueNoise noise(seed);
    const int n = cells + 1;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            float x = -1.0f + 2.0f * static_cast<float>(j) / static_cast<float>(cells);
            float z = -1.0f + 2.0f * static_cast<float>(i) / static_cast<float>(cells);
            float h = 0.0f, amp = 1.0f, freq = 2.0f, norm = 0.0f;
            for (int o = 0; o < 6; ++o) {  // fractal sum of octaves (fBm)
                h += amp * noise(x * freq + 17.0f * static_cast<float>(o), z * freq);
                norm += amp;
                amp *= 0.5f;
                freq *= 2.0f;
            }
            m.positions.emplace_back(x, height * (h / norm - 0.5f) * 2.0f, z);
        }
    for (int i = 0; i < cells; ++i)
        for (int j = 0; j < cells; ++j) {
            auto a = static_cast<unsigned>(i * n + j), b = a + 1, c = a + static_cast<unsigned>(n),
                 d = c + 1;
            m.triangles.emplace_back(a, c, d);  // counter-clockwise seen from above (+y)
            m.triangles.emplace_back(a, d, b);
        }
    finish_single(m);
    compute_vertex_normals(m);
    return m;
}

TriangleMesh make_cube(float h) {
    TriangleMesh m = single_object("cube");
    const glm::vec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    for (int a = 0; a < 3; ++a)
        for (float s : {1.0f, -1.0f}) {
            glm::vec3 n = s * axes[a], u = axes[(a + 1) % 3], v = axes[(a + 2) % 3];
            if (s < 0) std::swap(u, v);
            auto base = static_cast<unsigned>(m.positions.size());
            for (auto [cu, cv] : {std::pair{-1.f, -1.f}, {1.f, -1.f}, {1.f, 1.f}, {-1.f, 1.f}}) {
                m.positions.push_back(h * (n + cu * u + cv * v));
                m.normals.push_back(n);
            }
            m.triangles.emplace_back(base, base + 1, base + 2);
            m.triangles.emplace_back(base, base + 2, base + 3);
        }
    finish_single(m);
    return m;
}

TriangleMesh make_pair() {
    TriangleMesh torus = make_torus(0.8f, 0.3f);
    // Ring axis along z (y up before): rotate +90° about x.
    for (auto* v : {&torus.positions, &torus.normals})
        for (auto& p : *v) p = glm::vec3(p.x, -p.z, p.y);
    for (auto& p : torus.positions) p.x -= 1.4f;
    torus.object_names = {"torus"};
    TriangleMesh sphere = make_sphere(1.0f);
    for (auto& p : sphere.positions) p.x += 1.4f;
    sphere.object_names = {"sphere"};
    TriangleMesh m;
    append(m, torus);
    append(m, sphere);
    return m;
}

TriangleMesh builtin_mesh(const std::string& name) {
    if (name == "sphere") return make_sphere();
    if (name == "pair") return make_pair();
    if (name == "torus") return make_torus();
    if (name == "cube") return make_cube();
    if (name.rfind("terrain", 0) == 0) {
        int cells = 256;
        if (name.size() > 7) {
            if (name[7] != ':') throw InputError("unknown built-in mesh '" + name + "'");
            try {
                std::size_t used = 0;
                cells = std::stoi(name.substr(8), &used);
                if (used != name.size() - 8) throw std::invalid_argument("junk");
            } catch (const std::exception&) {
                throw InputError("builtin:terrain:CELLS needs an integer, got '" + name.substr(8) +
                                 "'");
            }
        }
        return make_terrain(cells);
    }
    throw InputError("unknown built-in mesh '" + name +
                     "' (valid: sphere, torus, cube, pair, terrain[:CELLS])");
}

}  // namespace depict::mesh
