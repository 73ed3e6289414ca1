#pragma once
//! \file X-Toon, the extended toon shader (thesis ch. 2), as an attribute stage: tone detail from
//! a 2D toon texture indexed by tone and a detail map, shape detail from abstracted normals,
//! and (thesis future work) several layers composited in one pass.
//!
//! Style (renderer "xtoon"): either one layer at the top level, or "layers": [...], up to four:
//!   {"renderer": "xtoon",
//!    "texture": "receding" | "file.png" | {spec, see toon_texture.h},
//!    "detail": {"map": "depth", "zmin": 2.0, "r": 4.0},
//!    "shape": {"abstraction": "ellipsoid", "weight": 0.5, "local": {detail map}},
//!    "blend": "normal", "opacity": 1}
//! Detail maps: none, depth (zmin, r), focus (focus: [x,y,z] | focus_pixel: [x,y] | focus_uv:
//! [u,v], zmin, r),
//! silhouette (r), highlight (s), motion (max_pixels), curvature (max), vertex (max; the mesh's
//! vertex colours), image (a screen-space PNG); "invert": true flips any of them.

#include <array>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "depict/gl/framebuffer.h"
#include "depict/gl/mesh_buffer.h"
#include "depict/gl/program.h"
#include "depict/gl/texture.h"
#include "depict/mesh/abstract_shapes.h"
#include "depict/render/frame.h"
#include "depict/scene/camera.h"
#include "depict/scene/style.h"

namespace depict::render {

enum class DetailMapKind {
    None,
    Depth,
    Focus,
    Silhouette,
    Highlight,
    Motion,
    Curvature,
    Vertex,
    Image
};

struct DetailMap {
    DetailMapKind kind = DetailMapKind::None;
    float zmin = 0.0f;               //!< depth, focus: > 0; 0 = automatic (from the framed model)
    float r = 0.0f;                  //!< depth, focus: > 1; silhouette: ≥ 0; 0 = automatic
    std::optional<glm::vec3> focus;  //!< focus point in world space
    std::optional<glm::vec2> focus_pixel;  //!< or the surface under this pixel
    std::optional<glm::vec2> focus_uv;     //!< or under this point in [0, 1]² of the image
    float s = 20.0f;                       //!< highlight shininess, ≥ 1
    float max = 0.0f;  //!< motion: pixels for D = 0; curvature/vertex: value for D = 1 (0 = auto)
    bool invert = false;
    image::Image image;  //!< for Image
};

enum class BlendMode { Normal, Multiply, Screen, Add };

struct XToonLayer {
    image::Image texture;  //!< 2D toon texture (toon_texture.h convention)
    DetailMap detail;
    mesh::Abstraction abstraction = mesh::Abstraction::None;
    float shape_weight = 0.0f;
    int smooth_iterations = 20;
    float smooth_strength = 0.5f;
    DetailMap local;  //!< local shape weight (None: the global weight alone)
    BlendMode blend = BlendMode::Normal;
    float opacity = 1.0f;
};

struct XToonStyle {
    std::vector<XToonLayer> layers;
    bool needs_motion() const;
};

//! \brief Read the X-Toon part of a style. \throw InputError naming the JSON path.
XToonStyle xtoon_from_style(const scene::Style& style);

//! \brief Detail of one map for given view-space quantities, as the shader computes it (for
//! tests and tools): `attribute` is the per-vertex value, `motion` the pixels moved, `zc` the
//! focus distance. Parameters must be resolved (no automatic zeros).
float detail_value(const DetailMap& d, const glm::vec3& p_view, const glm::vec3& n_view,
                   const glm::vec3& l_view, float attribute = 0.0f, float motion = 0.0f,
                   float zc = 0.0f);

struct ResolvedDetail;

class XToonRenderer {
  public:
    //! \brief Compile the program; a GL context must be current.
    XToonRenderer();

    //! \brief Upload a mesh with what the style's layers need (abstracted normals, curvature,
    //! vertex attributes), and the style's textures (set_style). Call again when the mesh or
    //! the layers' shapes change.
    void set_mesh(const mesh::TriangleMesh& mesh, const XToonStyle& xs);
    //! \brief A deforming mesh's vertices and normals for the next frames (the abstracted
    //! normals of shape layers stay the rest's).
    void set_vertices(const std::vector<glm::vec3>& positions,
                      const std::vector<glm::vec3>& normals);
    //! \brief Upload the style's textures and images; call when only the style changes (same
    //! shapes). draw() must then get the same style.
    void set_style(const XToonStyle& xs);

    //! \brief Render the mesh of set_mesh. `prev_view_projection` is last frame's world-to-clip
    //! matrix for the motion map (none: no motion).
    image::Image render(const scene::Camera& cam, const scene::Style& style, const XToonStyle& xs,
                        int width, int height, const glm::mat4* prev_view_projection = nullptr);
    void draw(const scene::Camera& cam, const scene::Style& style, const XToonStyle& xs, int width,
              int height, const glm::mat4* prev_view_projection = nullptr);
    gl::Framebuffer& target() { return frame_.resolved(); }
    //! \brief Objects moving on their own: set per frame with the previous frame's models
    //! too (the motion map follows them); empty: none move.
    ObjectPoses& poses() { return poses_; }
    //! \brief Passes (render/passes.h): draw beside the picture the surface over nothing (1,
    //! premultiplied) and each layer's detail value D (2: D of layer k in channel k);
    //! read_pass(k, …) reads the last frame's.
    void set_passes(bool on) {
        passes_ = on;
        frame_.set_extra_targets(on ? 2 : 0);
    }
    void read_pass(int k, image::Image& into) { frame_.resolved().read_into(k, into); }

  private:
    ObjectPoses poses_;
    //! The program specialised for a style's layers and which of their maps are folded into
    //! their texture this frame (compiled once per distinct signature).
    gl::Program& program_for(const XToonStyle& xs, const std::vector<int>& folds,
                             scene::ColorSource color);
    float style_peak_ = 1.0f;  //!< the layers' textures' lightest luminance (ColorSource)
    //! A map's automatic parameters resolved for this frame and camera.
    ResolvedDetail resolve(const DetailMap& d, const scene::Camera& cam, int width,
                           int height) const;
    std::map<std::string, gl::Program> programs_;
    std::unique_ptr<gl::MeshBuffer> gpu_;
    const mesh::TriangleMesh* mesh_ = nullptr;
    mesh::TriangleMesh mesh_copy_;
    glm::vec3 center_{0.0f};  //!< bounding-box centre, for the automatic detail parameters
    float radius_ = 1.0f;     //!< bounding radius, likewise (computed once, not per frame)
    float attribute_max_ = 1.0f;
    FrameTargets frame_;
    bool passes_ = false;
    std::vector<std::unique_ptr<gl::Texture2D>> textures_, images_;
    //! Per layer: its map folded into its texture along the map's proxy (xtoon.cpp), for the
    //! parameters in `key`; planned again when they change (an automatic depth range under a
    //! moving camera), the texture remade only when its rows' D change.
    struct Fold {
        std::array<float, 8> key{};
        int proxy = 0;  //!< detail_proxy's `fold`; 0: not folded, the formula per fragment
        glm::vec2 lookup{0.0f};
        std::vector<float> rows;
        std::unique_ptr<gl::Texture2D> texture;
    };
    std::vector<Fold> folds_;
    //! Layer i's fold for this frame's parameters, planned again only when they change.
    const Fold& fold_for(std::size_t i, const XToonLayer& l, const ResolvedDetail& r);
    std::unique_ptr<gl::Texture2D> blank_;
    bool opaque_ = true;
};

//! \brief The surface point under pixel (x, y) of a width×height view, by ray casting.
//! \throw InputError if the pixel sees no surface.
glm::vec3 pick_surface(const mesh::TriangleMesh& mesh, const scene::Camera& cam, int width,
                       int height, glm::vec2 pixel);

}  // namespace depict::render
