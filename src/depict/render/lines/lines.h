#pragma once
//! \file Line drawings from meshes: silhouettes, creases, borders and suggestive contours seen
//! by a camera, with hidden-line removal, chained into strokes (thesis ch. 4.3 and ch. 7.4:
//! lines from 3D renderings are a main input of simplification).
//!
//! - Silhouettes of the smooth surface: zero crossings of n·v, with n interpolated inside each
//!   triangle from its corners' normals and v the unit vector to the eye (perspective). Normals
//!   are smooth within crease-bounded regions, so flat faces produce no spurious crossings; a
//!   crease edge between a front- and a back-facing face is a silhouette too.
//! - Creases: edges whose faces meet at more than `crease_angle_deg`. Borders: edges of one face.
//! - Suggestive contours (DeCarlo et al. 2003): zero crossings of the radial curvature κ_r
//!   (the normal curvature along w, the view vector projected into the tangent plane) where its
//!   derivative along w is positive, D_w κ_r = C(ŵ,ŵ,ŵ) + 2 K cot θ > threshold (DeCarlo et al.
//!   2004), on front faces. Curvatures come from mesh/curvature.h, computed once per mesh.
//! - Visibility: each line point is compared with a depth buffer of the mesh (rasterised on the
//!   CPU, so no GL context is needed) within a tolerance; hidden runs are dropped or kept in a
//!   category of their own.
//! - Chaining: segments sharing an end (a mesh edge crossing or a vertex) are joined into long
//!   strokes; each stroke carries its nature and its object's name as category.

#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "depict/drawing/drawing.h"
#include "depict/mesh/curvature.h"
#include "depict/mesh/mesh.h"
#include "depict/scene/camera.h"

namespace depict::render::lines {

enum Kind : unsigned {
    kSilhouette = 1u << 0,
    kCrease = 1u << 1,
    kBorder = 1u << 2,
    kSuggestive = 1u << 3,
    kAllKinds = 15u,
};

//! \brief Parse "silhouette,crease,border,suggestive" (any subset, or "all").
//! \throw InputError naming an unknown kind.
unsigned parse_kinds(const std::string& list);

struct LineOptions {
    unsigned kinds = kAllKinds;
    float crease_angle_deg = 40.0f;  //!< dihedral angle above which an edge is a crease
    //! Minimum D_w κ_r for suggestive contours, in units of 1/(bounding radius)²: small values
    //! keep faint contours, large ones only strong concavities.
    float suggestive_threshold = 1.0f;
    bool keep_hidden = false;        //!< keep hidden parts as strokes in category "hidden/OBJECT"
    float depth_tolerance = 0.004f;  //!< visibility slack, fraction of the bounding radius
    float stroke_width = 1.5f;       //!< pixels
    float min_length_px = 2.0f;      //!< shorter strokes are dropped
};

//! \brief The view-independent part: welded mesh, adjacency, crease flags, smooth normals per
//! face corner, curvatures. Build once per mesh and extract many frames.
class LineMesh {
  public:
    LineMesh(const mesh::TriangleMesh& mesh, const LineOptions& options);
    const mesh::TriangleMesh& welded() const { return welded_; }
    std::size_t crease_edge_count() const;

    struct Edge {
        std::uint32_t v0, v1;           //!< welded vertices, v0 < v1
        std::int32_t f0 = -1, f1 = -1;  //!< adjacent faces (f1 = −1 on a border)
        bool crease = false;
    };

  private:
    friend class Extractor;
    mesh::TriangleMesh welded_;  // adjacency by shared vertex
    mesh::TriangleMesh smooth_;  // crease-split copy: smooth normals per corner
    mesh::Curvatures curv_;      // on smooth_
    std::vector<Edge> edges_;
    std::vector<glm::vec3> face_normals_;
    float radius_ = 1.0f;
};

struct LineStats {
    std::size_t segments = 0, strokes = 0, hidden_strokes = 0;
    std::size_t by_kind[4] = {0, 0, 0,
                              0};  //!< visible strokes: silhouette, crease, border, suggestive
};

//! \brief Buffers reused from frame to frame (depth and face-id buffers, per-vertex values,
//! segments): pass one to extract_lines for animations. One per thread.
//! \brief The counts of `depict lines --json` for a frame: strokes, hidden strokes, and the
//! visible strokes of each kind.
nlohmann::json stats_json(const LineStats& st);

class LineWorkspace {
  public:
    LineWorkspace();
    ~LineWorkspace();
    LineWorkspace(const LineWorkspace&) = delete;
    LineWorkspace& operator=(const LineWorkspace&) = delete;
    struct Buffers;

  private:
    friend drawing::Drawing extract_lines(const LineMesh&, const scene::Camera&, int, int,
                                          const LineOptions&, struct LineStats*, LineWorkspace*);
    std::unique_ptr<Buffers> buffers_;
};

//! \brief The line drawing of `mesh` seen by `camera` on a width × height canvas (pixels, y
//! down). Strokes are black, `stroke_width` wide; hidden ones (when kept) grey.
drawing::Drawing extract_lines(const LineMesh& mesh, const scene::Camera& camera, int width,
                               int height, const LineOptions& options, LineStats* stats = nullptr,
                               LineWorkspace* workspace = nullptr);

//! \brief Linear depth (distance along the focal axis) of the nearest surface per pixel,
//! +inf where there is none; row-major, y down. The visibility test's depth buffer.
std::vector<float> depth_buffer(const mesh::TriangleMesh& mesh, const scene::Camera& camera,
                                int width, int height);

}  // namespace depict::render::lines
