#pragma once
//! \file A TriangleMesh on the GPU: positions (location 0), normals (1), object id (2, uint),
//! texture coordinates (8, when the mesh has them), and its materials (shaders/common/
//! material.glsl: a per-object colour buffer and one texture array).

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
    //! \brief The mesh's vertex count (the GPU may hold more: a vertex on a texture seam is
    //! one per side of it).
    std::size_t vertex_count() const { return vertices_; }

    //! The texture unit and storage-buffer binding of the materials (common/material.glsl).
    static constexpr unsigned kMaterialTextureUnit = 8, kMaterialBinding = 3;
    //! \brief True when the mesh has materials.
    bool has_materials() const { return materials_ != 0; }
    //! \brief Bind the per-object material colours and the texture array for the next draw;
    //! returns the number of objects described (0 without materials: every object white).
    int bind_materials() const;

    //! \brief Replace the vertices and normals (a deforming mesh's frame; as many as the
    //! mesh's). \throw GlError on another count.
    void update_vertices(const std::vector<glm::vec3>& positions,
                         const std::vector<glm::vec3>& normals);
    //! \brief Add (or replace) a per-vertex attribute at `location` (≥ 3): one value per vertex.
    void set_attribute(unsigned location, const std::vector<glm::vec3>& values);
    void set_attribute(unsigned location, const std::vector<float>& values);

  private:
    void set_attribute(unsigned location, const void* data, std::size_t bytes, int components);
    void upload_materials(const mesh::TriangleMesh& mesh);
    unsigned vao_ = 0, vbo_[4] = {0, 0, 0, 0}, ibo_ = 0;
    std::vector<unsigned> extra_;  // buffers of set_attribute
    std::size_t triangles_ = 0, vertices_ = 0;
    //! The mesh vertex of each GPU vertex, when seams split some (empty: the same).
    std::vector<std::uint32_t> source_;
    unsigned materials_ = 0, textures_ = 0;
    int material_objects_ = 0;
};

}  // namespace depict::gl
