#pragma once
//! \file TriangleMesh: welded positions, per-vertex normals, triangles, and the object each
//! triangle belongs to (a file with several objects loads as one mesh with object ids).

#include <cstdint>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <memory>
#include <string>
#include <vector>

namespace depict::mesh {

struct Bounds {
    glm::vec3 min{0.0f}, max{0.0f};
    glm::vec3 center() const { return 0.5f * (min + max); }
    glm::vec3 extent() const { return max - min; }
    float diagonal() const;
};

//! \brief A camera the mesh file defines (glTF, Collada, FBX, … through assimp), placed in world
//! space by its node: where it is, where it looks, its field of view and clip planes.
struct FileCamera {
    std::string name;
    bool orthographic = false;
    glm::vec3 eye{0.0f}, direction{0.0f, 0.0f, -1.0f}, up{0.0f, 1.0f, 0.0f};
    float fov_y_deg = 0.0f;    //!< perspective: the vertical field of view
    float aspect = 0.0f;       //!< the width / height the file states (0: none)
    float near_plane = 0.0f;   //!< 0: none stated
    float far_plane = 0.0f;    //!< 0: none stated
    float half_height = 0.0f;  //!< orthographic: half the view's height, in world units
    //! The node that places it (an index into NodeGraph::nodes; -1: none): what an animation of
    //! the node moves.
    int node = -1;
};

//! \brief A light the mesh file defines, placed in world space by its node.
struct FileLight {
    std::string name;
    enum class Type { Directional, Point, Spot } type = Type::Point;
    glm::vec3 position{0.0f};                //!< point, spot
    glm::vec3 direction{0.0f, 0.0f, -1.0f};  //!< directional, spot: where the light travels
    glm::vec3 color{1.0f};                   //!< linear RGB times the file's intensity
    float inner_cone_deg = 0.0f, outer_cone_deg = 45.0f;  //!< spot: half-angles
};

//! \brief A texture a material uses, decoded: 8-bit RGBA in sRGB, rows from the top.
struct Texture {
    std::string name;  //!< the file it came from, or "*N" for the file's embedded texture N
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgba;  //!< width × height × 4 bytes
};

//! \brief An object's material as the file gives it: the base colour factor (glTF
//! metallic-roughness) or the diffuse colour (OBJ, FBX, Collada), times its texture if any.
struct Material {
    std::string name;
    glm::vec4 base_color{1.0f};  //!< linear RGB, straight alpha (the opacity)
    int texture = -1;            //!< index into MaterialSet::textures; -1: none
    //! How the texture continues outside [0, 1] in u and in v (glTF's sampler wrapS, wrapT).
    enum class Wrap {
        Repeat = 0,
        Mirror = 1,
        Clamp = 2
    } wrap_u = Wrap::Repeat,
      wrap_v = Wrap::Repeat;
};

//! \brief The materials and textures of a file, shared by every copy of its mesh (a posed
//! mesh per frame does not copy the textures).
struct MaterialSet {
    std::vector<Material> materials;
    std::vector<Texture> textures;
};

//! \brief A node of the file's hierarchy: its parent (an earlier node; -1 for the root) and its
//! transform relative to it, as a matrix and as translation, rotation and scale (what keys set).
struct Node {
    std::string name;
    int parent = -1;
    glm::mat4 local{1.0f};
    glm::vec3 translation{0.0f}, scale{1.0f};
    glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};
};

//! \brief The keys of one node in an animation; a channel without keys of a kind keeps the
//! node's own value of it. Times in seconds, increasing.
struct NodeKeys {
    int node = 0;
    std::vector<double> position_times, rotation_times, scale_times;
    std::vector<glm::vec3> positions, scales;
    std::vector<glm::quat> rotations;
};

//! \brief The morph-target weights of one node's meshes in an animation (glTF "weights"
//! channels, FBX blend-shape channels): per key, a weight per target.
struct MorphKeys {
    int node = 0;
    std::uint32_t targets = 0;   //!< weights a key
    std::vector<double> times;   //!< seconds, increasing
    std::vector<float> weights;  //!< times.size() × targets
};

//! \brief A keyframe animation of the file (glTF animation, Collada clip, FBX take, 3DS track).
struct NodeAnimation {
    std::string name;
    double duration = 0.0;  //!< seconds: the last key's time
    //! The file stated no rate (3DS): its times are in frames, played one key frame per
    //! output frame (seconds = ticks / --fps).
    bool in_frames = false;
    std::vector<NodeKeys> channels;
    std::vector<MorphKeys> morphs;
};

//! \brief The file's node hierarchy and animations, shared by every copy of its mesh: which
//! node places each object (its vertices are stored where the nodes' own transforms put them).
struct NodeGraph {
    std::vector<Node> nodes;       //!< parents before their children
    std::vector<int> object_node;  //!< per object, its node (-1: none)
    std::vector<NodeAnimation> animations;
};

//! \brief How a file deforms its vertices, per vertex of the mesh (in its order): skinning by
//! bones (glTF skins, FBX and Collada bones: each vertex follows up to four nodes, weighted)
//! and morph targets (glTF targets, FBX blend shapes: offsets blended by animated weights).
//! Kept through weld, split_creases and append (remapped); what a frame makes of it is
//! scene::FileAnimation::deform's.
struct Deformation {
    std::vector<glm::vec3> base;  //!< the vertices as stored (the rest the rest is relative to)
    //! Per bone, its node and the matrix taking a stored vertex into the bone's space (the
    //! inverse bind matrix after the inverse of the mesh node's world, which placed it).
    std::vector<int> bone_node;
    std::vector<glm::mat4> bone_offset;
    //! Per vertex its bones and weights (summing to 1, or all 0: the vertex is not skinned);
    //! both empty without bones.
    std::vector<glm::uvec4> joints;
    std::vector<glm::vec4> weights;
    struct Target {
        std::uint32_t object = 0;      //!< the object it deforms
        std::uint32_t index = 0;       //!< its place among the object's targets (the weights')
        float weight = 0.0f;           //!< the file's weight without an animation
        std::vector<glm::vec3> delta;  //!< per vertex (of the whole mesh; 0 off the object)
    };
    std::vector<Target> targets;

    bool skinned() const { return !joints.empty(); }
    //! \brief The same deformation for vertices taken from these (new vertex i is old vertex
    //! source[i]; kNoVertex: a vertex that does not deform).
    Deformation remapped(const std::vector<std::uint32_t>& source,
                         const std::vector<glm::vec3>& positions) const;
    static constexpr std::uint32_t kNoVertex = 0xFFFFFFFFu;
};

//! Marks an object without a material (object_material): it is white, as glTF's default.
inline constexpr std::uint32_t kNoMaterial = 0xFFFFFFFFu;

struct TriangleMesh {
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;            //!< per vertex, unit length
    std::vector<glm::uvec3> triangles;         //!< counter-clockwise seen from outside
    std::vector<std::uint32_t> vertex_object;  //!< object id of each vertex
    std::vector<std::string> object_names;     //!< indexed by object id
    //! Optional per-vertex scalar (a user map: the luminance of the file's vertex colours);
    //! empty, or one value per vertex.
    std::vector<float> attribute;
    //! The cameras the file defines, in its order (none for most formats).
    std::vector<FileCamera> cameras;
    //! The lights the file defines (directional, point, spot; ambient and area lights left out).
    std::vector<FileLight> lights;
    //! The file's materials (null: none, as for OBJ without MTL, PLY, STL, the built-ins).
    std::shared_ptr<const MaterialSet> materials;
    //! The material of each object (an index into materials->materials, or kNoMaterial);
    //! empty when there are no materials.
    std::vector<std::uint32_t> object_material;
    //! Texture coordinates per triangle corner (3 per triangle, in triangle order), or empty.
    //! Per corner, not per vertex, so welding and crease splitting keep the topology and the
    //! texture seams alike. OpenGL's convention: v = 0 is the image's bottom row.
    std::vector<glm::vec2> corner_uvs;
    //! The file's nodes and keyframe animations (null: none, as for OBJ, PLY, the built-ins).
    std::shared_ptr<const NodeGraph> nodes;
    //! The file's skinning and morph targets (null: nothing deforms).
    std::shared_ptr<const Deformation> deformation;

    std::size_t vertex_count() const { return positions.size(); }
    std::size_t triangle_count() const { return triangles.size(); }
    std::size_t object_count() const { return object_names.size(); }
    bool has_materials() const { return materials && !materials->materials.empty(); }
    //! \brief Object k's material, or nullptr (no materials, or none for that object).
    const Material* material_of(std::size_t object) const;
    Bounds bounds() const;
    //! \brief Radius of the smallest sphere around bounds().center() holding every vertex.
    float bounding_radius() const;
};

//! \brief Angle-weighted vertex normals (Thürmer & Wüthrich 1998): each triangle contributes
//! its unit normal times the angle at the vertex, so normals do not depend on the tessellation.
void compute_vertex_normals(TriangleMesh& mesh);

//! \brief Keep hard edges: where the angle between two adjacent faces exceeds `angle_deg`,
//! the vertices of the shared edge are split so each side gets its own vertex (and, after
//! compute_vertex_normals, its own normal). Returns the number of vertices added.
std::size_t split_creases(TriangleMesh& mesh, float angle_deg);

//! \brief One mesh per object id (object names kept, vertices renumbered).
std::vector<TriangleMesh> split_by_object(const TriangleMesh& mesh);

//! \brief Merge vertices with identical positions within each object; drop triangles that
//! become degenerate (repeated vertex or zero area). Returns the number of triangles dropped.
std::size_t weld(TriangleMesh& mesh);

//! \brief Check a mesh is usable: vertices finite, indices in range, at least one triangle with
//! non-zero area. \throw InputError naming `source`.
void validate(const TriangleMesh& mesh, const std::string& source);

//! \brief Append `other` to `mesh`, giving its objects new ids after the existing ones (and no
//! node: `mesh`'s nodes and animations stay, `other`'s are not merged).
void append(TriangleMesh& mesh, const TriangleMesh& other);

//! \brief The bounding box of each object (object_count() of them, at least one).
std::vector<Bounds> object_bounds(const TriangleMesh& mesh);

//! \brief A copy with each object moved by its model matrix (`models[k]` for object k; an
//! object without one stays): positions by the matrix, normals by its inverse transpose,
//! renormalised.
TriangleMesh posed(const TriangleMesh& mesh, const std::vector<glm::mat4>& models);

}  // namespace depict::mesh
