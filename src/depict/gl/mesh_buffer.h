#pragma once
//! \file A TriangleMesh on the GPU: positions (location 0), normals (1), object id (2, uint).

#include <vector>

#include "depict/mesh/mesh.h"

namespace depict::gl {

class MeshBuffer {
  public:
    explicit MeshBuffer(const mesh::TriangleMesh& mesh);
    ~MeshBuffer();
    MeshBuffer(const MeshBuffer&) = delete;
    MeshBuffer& operator=(const MeshBuffer&) = delete;

    void draw() const;
    std::size_t triangle_count() const { return triangles_; }
    std::size_t vertex_count() const { return vertices_; }

    //! \brief Add (or replace) a per-vertex attribute at `location` (≥ 3): one value per vertex.
    void set_attribute(unsigned location, const std::vector<glm::vec3>& values);
    void set_attribute(unsigned location, const std::vector<float>& values);

  private:
    void set_attribute(unsigned location, const void* data, std::size_t bytes, int components);
    unsigned vao_ = 0, vbo_[3] = {0, 0, 0}, ibo_ = 0;
    std::vector<unsigned> extra_;  // buffers of set_attribute
    std::size_t triangles_ = 0, vertices_ = 0;
};

}  // namespace depict::gl
