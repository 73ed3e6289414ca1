#pragma once
//! \file A TriangleMesh on the GPU: positions (location 0), normals (1), object id (2, uint).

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

private:
    unsigned vao_ = 0, vbo_[3] = {0, 0, 0}, ibo_ = 0;
    std::size_t triangles_ = 0;
};

}  // namespace depict::gl
