#include "depict/gl/mesh_buffer.h"

#include <epoxy/gl.h>

#include <algorithm>
#include <cstring>
#include <unordered_map>

#include "depict/core/error.h"
#include "depict/gl/context.h"

namespace depict::gl {

namespace {

// The mesh as the GPU draws it: one vertex per (vertex, texture coordinate) pair, so the
// corners on either side of a texture seam keep their own coordinates. The rest of the mesh
// (normals, objects) is shared, so shading stays smooth across the seam.
struct GpuVertices {
    std::vector<std::uint32_t> source;  // mesh vertex of each GPU vertex
    std::vector<glm::vec2> uvs;         // (u, 1 - v): t = 0 is the image's top row
    std::vector<glm::uvec3> triangles;
};

GpuVertices split_seams(const mesh::TriangleMesh& m) {
    GpuVertices g;
    std::unordered_map<std::uint64_t, std::uint32_t> first;  // (vertex, uv) hash → GPU vertex
    std::vector<std::uint32_t> next;                         // chain of GPU vertices per key
    first.reserve(m.positions.size());
    g.triangles.resize(m.triangles.size());
    for (std::size_t f = 0; f < m.triangles.size(); ++f)
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t v = m.triangles[f][k];
            const glm::vec2 uv(m.corner_uvs[3 * f + k].x, 1.0f - m.corner_uvs[3 * f + k].y);
            std::uint32_t ub[2];
            std::memcpy(ub, &uv, sizeof ub);
            const std::uint64_t key = (static_cast<std::uint64_t>(v) << 32) ^
                                      (ub[0] * 0x9E3779B1u) ^ (ub[1] * 0x85EBCA77u);
            auto [it, fresh] = first.try_emplace(key, UINT32_MAX);
            std::uint32_t at = it->second;
            while (at != UINT32_MAX && !(g.source[at] == v && g.uvs[at] == uv)) at = next[at];
            if (at == UINT32_MAX) {
                at = static_cast<std::uint32_t>(g.source.size());
                g.source.push_back(v);
                g.uvs.push_back(uv);
                next.push_back(it->second);
                it->second = at;
            }
            g.triangles[f][k] = at;
        }
    return g;
}

template <class T>
std::vector<T> gathered(const std::vector<T>& values, const std::vector<std::uint32_t>& source) {
    if (source.empty()) return values;
    std::vector<T> out(source.size());
    for (std::size_t i = 0; i < source.size(); ++i) out[i] = values[source[i]];
    return out;
}

}  // namespace

MeshBuffer::MeshBuffer(const mesh::TriangleMesh& m)
    : triangles_(m.triangles.size()), vertices_(m.positions.size()) {
    if (m.normals.size() != m.positions.size())
        throw GlError("MeshBuffer: mesh has no per-vertex normals");
    std::vector<std::uint32_t> objects = m.vertex_object;
    objects.resize(m.positions.size(), 0);
    const bool textured = !m.corner_uvs.empty() && m.corner_uvs.size() == 3 * m.triangles.size();
    GpuVertices g;
    if (textured) g = split_seams(m);
    source_ = std::move(g.source);
    const std::vector<glm::vec3> positions = gathered(m.positions, source_);
    const std::vector<glm::vec3> normals = gathered(m.normals, source_);
    objects = gathered(objects, source_);
    const std::vector<glm::uvec3>& triangles = textured ? g.triangles : m.triangles;
    glCreateVertexArrays(1, &vao_);
    glCreateBuffers(textured ? 4 : 3, vbo_);
    glCreateBuffers(1, &ibo_);
    // Vertices and normals may be replaced (update_vertices: a deforming mesh's frames).
    glNamedBufferStorage(vbo_[0], static_cast<GLsizeiptr>(positions.size() * sizeof(glm::vec3)),
                         positions.data(), GL_DYNAMIC_STORAGE_BIT);
    glNamedBufferStorage(vbo_[1], static_cast<GLsizeiptr>(normals.size() * sizeof(glm::vec3)),
                         normals.data(), GL_DYNAMIC_STORAGE_BIT);
    glNamedBufferStorage(vbo_[2], static_cast<GLsizeiptr>(objects.size() * sizeof(std::uint32_t)),
                         objects.data(), 0);
    glNamedBufferStorage(ibo_, static_cast<GLsizeiptr>(triangles.size() * sizeof(glm::uvec3)),
                         triangles.data(), 0);
    glVertexArrayVertexBuffer(vao_, 0, vbo_[0], 0, sizeof(glm::vec3));
    glVertexArrayVertexBuffer(vao_, 1, vbo_[1], 0, sizeof(glm::vec3));
    glVertexArrayVertexBuffer(vao_, 2, vbo_[2], 0, sizeof(std::uint32_t));
    for (GLuint a = 0; a < 3; ++a) {
        glEnableVertexArrayAttrib(vao_, a);
        glVertexArrayAttribBinding(vao_, a, a);
    }
    glVertexArrayAttribFormat(vao_, 0, 3, GL_FLOAT, GL_FALSE, 0);
    glVertexArrayAttribFormat(vao_, 1, 3, GL_FLOAT, GL_FALSE, 0);
    glVertexArrayAttribIFormat(vao_, 2, 1, GL_UNSIGNED_INT, 0);
    if (textured) {
        glNamedBufferStorage(vbo_[3], static_cast<GLsizeiptr>(g.uvs.size() * sizeof(glm::vec2)),
                             g.uvs.data(), 0);
        glVertexArrayVertexBuffer(vao_, 8, vbo_[3], 0, sizeof(glm::vec2));
        glEnableVertexArrayAttrib(vao_, 8);
        glVertexArrayAttribBinding(vao_, 8, 8);
        glVertexArrayAttribFormat(vao_, 8, 2, GL_FLOAT, GL_FALSE, 0);
    }
    glVertexArrayElementBuffer(vao_, ibo_);
    if (m.has_materials()) upload_materials(m);
    check_error("uploading a mesh");
}

void MeshBuffer::update_vertices(const std::vector<glm::vec3>& positions,
                                 const std::vector<glm::vec3>& normals) {
    if (positions.size() != vertices_ || normals.size() != vertices_)
        throw GlError("MeshBuffer::update_vertices: " + std::to_string(positions.size()) +
                      " vertices for a mesh of " + std::to_string(vertices_));
    // Without texture seams the GPU holds the mesh's vertices as they are: no copy.
    auto upload = [&](unsigned vbo, const std::vector<glm::vec3>& values) {
        const std::vector<glm::vec3> split =
            source_.empty() ? std::vector<glm::vec3>() : gathered(values, source_);
        const std::vector<glm::vec3>& v = source_.empty() ? values : split;
        glNamedBufferSubData(vbo, 0, static_cast<GLsizeiptr>(v.size() * sizeof(glm::vec3)),
                             v.data());
    };
    upload(vbo_[0], positions);
    upload(vbo_[1], normals);
    check_error("updating a mesh's vertices");
}

// Per object two vec4: the material's colour (linear, straight alpha) and (texture layer or
// -1, wrap in u, wrap in v, 0) (mesh::Material::Wrap's numbers). The textures share one array at
// the largest one's size (at most 2048 a side; the others resampled), since a shader may only index
// sampler arrays uniformly and a draw covers every object.
void MeshBuffer::upload_materials(const mesh::TriangleMesh& m) {
    const std::size_t objects = std::max<std::size_t>(1, m.object_count());
    std::vector<glm::vec4> data(2 * objects, glm::vec4(1.0f));
    for (std::size_t k = 0; k < objects; ++k) {
        const mesh::Material* mat = m.material_of(k);
        data[2 * k] = mat ? mat->base_color : glm::vec4(1.0f);
        data[2 * k + 1] = glm::vec4(mat && !source_.empty() ? mat->texture : -1,
                                    mat ? static_cast<float>(mat->wrap_u) : 0.0f,
                                    mat ? static_cast<float>(mat->wrap_v) : 0.0f, 0.0f);
    }
    glCreateBuffers(1, &materials_);
    glNamedBufferStorage(materials_, static_cast<GLsizeiptr>(data.size() * sizeof(glm::vec4)),
                         data.data(), 0);
    material_objects_ = static_cast<int>(objects);
    const auto& textures = m.materials->textures;
    int w = 1, h = 1;
    for (const auto& t : textures) w = std::max(w, t.width), h = std::max(h, t.height);
    w = std::min(w, 2048), h = std::min(h, 2048);
    const int layers = std::max<int>(1, static_cast<int>(textures.size()));
    int levels = 1;
    while ((std::max(w, h) >> levels) > 0) ++levels;
    glCreateTextures(GL_TEXTURE_2D_ARRAY, 1, &textures_);
    glTextureStorage3D(textures_, levels, GL_SRGB8_ALPHA8, w, h, layers);
    std::vector<std::uint8_t> layer(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4,
                                    255);
    for (std::size_t l = 0; l < textures.size(); ++l) {
        const auto& t = textures[l];
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {  // nearest texel at the layer's size
                const int sx = std::min(t.width - 1, x * t.width / w);
                const int sy = std::min(t.height - 1, y * t.height / h);
                std::memcpy(&layer[(static_cast<std::size_t>(y) * w + x) * 4],
                            &t.rgba[(static_cast<std::size_t>(sy) * t.width + sx) * 4], 4);
            }
        glTextureSubImage3D(textures_, 0, 0, 0, static_cast<GLint>(l), w, h, 1, GL_RGBA,
                            GL_UNSIGNED_BYTE, layer.data());
    }
    if (textures.empty())
        glTextureSubImage3D(textures_, 0, 0, 0, 0, w, h, 1, GL_RGBA, GL_UNSIGNED_BYTE,
                            layer.data());
    glGenerateTextureMipmap(textures_);
    glTextureParameteri(textures_, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTextureParameteri(textures_, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTextureParameteri(textures_, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTextureParameteri(textures_, GL_TEXTURE_WRAP_T, GL_REPEAT);
}

int MeshBuffer::bind_materials() const {
    if (materials_ == 0) return 0;
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kMaterialBinding, materials_);
    glBindTextureUnit(kMaterialTextureUnit, textures_);
    return material_objects_;
}

void MeshBuffer::set_attribute(unsigned location, const std::vector<glm::vec3>& v) {
    if (v.size() != vertices_)
        throw GlError("MeshBuffer: attribute size differs from the vertex count");
    const auto g = gathered(v, source_);
    set_attribute(location, g.data(), g.size() * sizeof(glm::vec3), 3);
}
void MeshBuffer::set_attribute(unsigned location, const std::vector<float>& v) {
    if (v.size() != vertices_)
        throw GlError("MeshBuffer: attribute size differs from the vertex count");
    const auto g = gathered(v, source_);
    set_attribute(location, g.data(), g.size() * sizeof(float), 1);
}
void MeshBuffer::set_attribute(unsigned location, const void* data, std::size_t bytes,
                               int components) {
    if (location < 3 || location > 15 || location == 8)
        throw GlError("MeshBuffer: attribute locations 3..7 and 9..15 are free");
    GLuint buf = 0;
    glCreateBuffers(1, &buf);
    glNamedBufferStorage(buf, static_cast<GLsizeiptr>(bytes), data, 0);
    extra_.push_back(buf);
    glVertexArrayVertexBuffer(vao_, location, buf, 0,
                              static_cast<GLsizei>(components * sizeof(float)));
    glEnableVertexArrayAttrib(vao_, location);
    glVertexArrayAttribBinding(vao_, location, location);
    glVertexArrayAttribFormat(vao_, location, components, GL_FLOAT, GL_FALSE, 0);
    check_error("adding a vertex attribute");
}

MeshBuffer::~MeshBuffer() {
    if (!extra_.empty()) glDeleteBuffers(static_cast<GLsizei>(extra_.size()), extra_.data());
    glDeleteBuffers(4, vbo_);
    if (materials_ != 0) glDeleteBuffers(1, &materials_);
    if (textures_ != 0) glDeleteTextures(1, &textures_);
    glDeleteBuffers(1, &ibo_);
    glDeleteVertexArrays(1, &vao_);
}

void MeshBuffer::draw() const {
    glBindVertexArray(vao_);
    glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(triangles_ * 3), GL_UNSIGNED_INT, nullptr);
    glBindVertexArray(0);
}

}  // namespace depict::gl
