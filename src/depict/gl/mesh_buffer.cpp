#include "depict/gl/mesh_buffer.h"

#include <epoxy/gl.h>

#include "depict/core/error.h"
#include "depict/gl/context.h"

namespace depict::gl {

MeshBuffer::MeshBuffer(const mesh::TriangleMesh& m)
    : triangles_(m.triangles.size()), vertices_(m.positions.size()) {
    if (m.normals.size() != m.positions.size())
        throw GlError("MeshBuffer: mesh has no per-vertex normals");
    std::vector<std::uint32_t> objects = m.vertex_object;
    objects.resize(m.positions.size(), 0);
    glCreateVertexArrays(1, &vao_);
    glCreateBuffers(3, vbo_);
    glCreateBuffers(1, &ibo_);
    glNamedBufferStorage(vbo_[0], static_cast<GLsizeiptr>(m.positions.size() * sizeof(glm::vec3)),
                         m.positions.data(), 0);
    glNamedBufferStorage(vbo_[1], static_cast<GLsizeiptr>(m.normals.size() * sizeof(glm::vec3)),
                         m.normals.data(), 0);
    glNamedBufferStorage(vbo_[2], static_cast<GLsizeiptr>(objects.size() * sizeof(std::uint32_t)),
                         objects.data(), 0);
    glNamedBufferStorage(ibo_, static_cast<GLsizeiptr>(m.triangles.size() * sizeof(glm::uvec3)),
                         m.triangles.data(), 0);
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
    glVertexArrayElementBuffer(vao_, ibo_);
    check_error("uploading a mesh");
}

void MeshBuffer::set_attribute(unsigned location, const std::vector<glm::vec3>& v) {
    if (v.size() != vertices_)
        throw GlError("MeshBuffer: attribute size differs from the vertex count");
    set_attribute(location, v.data(), v.size() * sizeof(glm::vec3), 3);
}
void MeshBuffer::set_attribute(unsigned location, const std::vector<float>& v) {
    if (v.size() != vertices_)
        throw GlError("MeshBuffer: attribute size differs from the vertex count");
    set_attribute(location, v.data(), v.size() * sizeof(float), 1);
}
void MeshBuffer::set_attribute(unsigned location, const void* data, std::size_t bytes,
                               int components) {
    if (location < 3 || location > 15)
        throw GlError("MeshBuffer: attribute locations 3..15 are free");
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
    glDeleteBuffers(3, vbo_);
    glDeleteBuffers(1, &ibo_);
    glDeleteVertexArrays(1, &vao_);
}

void MeshBuffer::draw() const {
    glBindVertexArray(vao_);
    glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(triangles_ * 3), GL_UNSIGNED_INT, nullptr);
    glBindVertexArray(0);
}

}  // namespace depict::gl
