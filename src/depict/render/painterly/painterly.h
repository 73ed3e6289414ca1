#pragma once
//! \file Painterly rendering (thesis ch. 3): a 3D model painted with strokes in the style a
//! user chooses, while silhouettes, colour and lighting stay readable, coherent as the camera,
//! the objects or the light move. Three stages (ch. 3.2):
//!  - attributes: colour from any shading (a toon, Lambert or X-Toon style), linear eye depth,
//!    normals, principal curvature directions and magnitudes, object ids (G-buffers); colour
//!    and depth box-blurred at the painting scale ε;
//!  - distribution: per object a particle octree (mesh/particles.h) cut each frame at k·ε, so
//!    the stroke density follows the view (zooming in adds strokes);
//!  - strokes: attributes at the anchor (orientation, thickness, length, bending, jitter), fuzzy
//!    visibility, true stroke marching on the GPU with colour (ΔE in Lab) and depth cut-offs,
//!    aging of every stroke that appears or disappears, quad strips back to front with a brush.
//! Several layers (each its own ε, shading and strokes) are composited in order.
//!
//! Style: {"renderer": "painterly", "background": …, "lights": […], "painterly": {
//!   "aging_frames": 8, "particle_jitter": 0.2,
//!   "layers": [{ …a layer… }, …] } } — or the layer's keys directly in "painterly" for one.
//! A layer: "epsilon" (px, 10), "k" (1), "shading" ("lambert"; any style name or file whose
//! renderer is toon, lambert, phong or xtoon), "length" (px, 30), "thickness" (fraction of ε, 1),
//! "thickness_from": "global"|"slant"|"curvature"|"curvature_magnitude", "thickness_weight" (1),
//! "orientation": "global"|"silhouette"|"curvature", "angle" (degrees, 45), "rotation" (degrees),
//! "bending" (degrees the stroke turns over its length), "wiggle" (a sideways sine wave along
//! the stroke, amplitude in thicknesses, 0), "wiggle_waves" (1.5), "color_threshold" (ΔE, 15, or
//! false), "depth_threshold" (fraction of the model's radius, 0.08, or false), "visibility"
//! (fraction of the radius, 0.03, or false), "jitter": {"color" ΔE, "size", "angle" degrees,
//! "length", "thickness", "bending" degrees, "wiggle" thicknesses} (each per stroke, seeded by its
//! id, and changing only its attribute; "size" scales length and thickness together), "brush":
//! "square"|"round"|"pencil"|"paint"|"wash"|"FILE.png", "end_fade" (0–1), "opacity" (0–1).

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "depict/core/binary.h"
#include "depict/gl/framebuffer.h"
#include "depict/gl/mesh_buffer.h"
#include "depict/gl/program.h"
#include "depict/gl/texture.h"
#include "depict/image/image.h"
#include "depict/mesh/particles.h"
#include "depict/render/frame.h"
#include "depict/scene/camera.h"
#include "depict/scene/style.h"

namespace depict::render {

class ToonRenderer;
class XToonRenderer;

enum class StrokeOrientation { Global, Silhouette, Curvature };
//! What thins the strokes: nothing, the slant |n·v| (true view vector), the Gaussian
//! curvature, or the curvature's magnitude (both normalised by their 95th percentile).
enum class StrokeThickness { Global, Slant, Curvature, CurvatureMagnitude };
enum class Brush { Square, Round, Pencil, Paint, Wash, Picture };

struct PainterlyLayer {
    float epsilon = 10.0f;  //!< the painting scale: the largest stroke thickness (pixels)
    float k = 1.0f;         //!< coverage: a node is refined while its projection exceeds k·ε
    std::string shading = "lambert";
    scene::Style shading_style;  //!< loaded from `shading`
    float length = 30.0f, thickness = 1.0f;
    StrokeThickness thickness_from = StrokeThickness::Global;
    float thickness_weight = 1.0f;
    StrokeOrientation orientation = StrokeOrientation::Global;
    float angle_deg = 45.0f, rotation_deg = 0.0f, bending_deg = 0.0f;
    float wiggle = 0.0f;            //!< a sideways sine wave's amplitude, in thicknesses
    float wiggle_waves = 1.5f;      //!< its waves over the stroke's full length
    float color_threshold = 15.0f;  //!< ΔE; < 0: no colour cut-off
    float depth_threshold = 0.08f;  //!< fraction of the model's radius; < 0: none
    float visibility = 0.03f;       //!< fraction of the model's radius; < 0: no test
    float jitter_color = 4.0f, jitter_size = 0.15f, jitter_angle_deg = 8.0f;
    float jitter_length = 0.0f, jitter_thickness = 0.0f, jitter_bending_deg = 0.0f,
          jitter_wiggle = 0.0f;
    Brush brush = Brush::Round;
    image::Image brush_image;  //!< Brush::Picture: alpha (or darkness) across × along
    float end_fade = 1.0f, opacity = 1.0f;
};

struct PainterlyStyle {
    std::vector<PainterlyLayer> layers;
    int aging_frames = 8;
    float particle_jitter = 0.2f;
};

//! \throw InputError with the JSON path of a bad value.
PainterlyStyle painterly_from_style(const scene::Style& style);

//! \brief What a layer did in the last frame.
struct PainterlyStats {
    std::size_t anchors = 0;      //!< particles the cut selected
    std::size_t drawn = 0;        //!< strokes drawn (aging ones included)
    std::size_t appeared = 0;     //!< strokes that began to fade in
    std::size_t disappeared = 0;  //!< strokes that began to fade out
    std::size_t fading_in = 0, fading_out = 0;
    std::size_t subdivided = 0;  //!< triangles split at run time
};

//! \brief A stroke of the last frame, as drawn (for tests and reports): pixel positions with
//! y up (GL window coordinates).
struct StrokeRecord {
    std::uint64_t id = 0;
    glm::vec2 anchor{0.0f}, direction{1.0f, 0.0f};
    float thickness = 0, back = 0, forward = 0, curvature = 0, depth = 0, age = 0;
    float length = 0;  //!< the full length before marching (caps included)
    float wiggle = 0;  //!< the sideways wave's amplitude (pixels)
    glm::vec3 color{0.0f};
    bool visible = false;
    std::uint32_t object = 0;
};

class PainterlyRenderer {
  public:
    //! \brief Build the particle trees and upload the mesh; a GL context must be current.
    PainterlyRenderer(const mesh::TriangleMesh& mesh, const PainterlyStyle& ps,
                      std::uint64_t seed = 1);
    ~PainterlyRenderer();
    PainterlyRenderer(const PainterlyRenderer&) = delete;
    PainterlyRenderer& operator=(const PainterlyRenderer&) = delete;

    //! \brief Paint a frame. `continuing`: this frame follows the last one of an animation, so
    //! strokes age in and out; false (a first frame or a still): every stroke at full age.
    //! `layers` (passes, render/passes.h): each layer's strokes alone over nothing as well
    //! (premultiplied), one image per layer (those it holds reused).
    image::Image render(const scene::Camera& cam, const scene::Style& style, int width, int height,
                        bool continuing, std::vector<image::Image>* layers = nullptr);
    //! \brief The state render() leaves (which strokes live, their ages and looks) without
    //! painting: replaying the frames before a shard of a sequence. `exact`: the strokes' looks
    //! as render() computes them; false: only which strokes are visible (cheaper: no shading,
    //! no blur, no marching), enough for frames more than aging_frames + 1 before the next
    //! painted one, whose looks are gone by then.
    void replay(const scene::Camera& cam, const scene::Style& style, int width, int height,
                bool continuing, bool exact);
    //! \brief The strokes' state (ages, anchors, looks) as bytes, and back.
    void save_state(ByteWriter& out) const;
    //! \throw InputError for a state of another style (layer count) or a damaged one.
    void load_state(ByteReader& in);
    //! \brief Objects moving on their own: set per frame (empty: none move).
    void set_object_models(const std::vector<glm::mat4>& models);
    //! \brief A deforming mesh's vertices and normals for the next frames: the pictures under
    //! the strokes, and the particles the strokes are anchored on (ParticleTree::refit).
    void set_vertices(const std::vector<glm::vec3>& positions,
                      const std::vector<glm::vec3>& normals);

    const std::vector<PainterlyStats>& stats() const { return stats_; }
    const std::vector<StrokeRecord>& strokes(std::size_t layer) const { return records_[layer]; }

  private:
    struct StrokeState {
        float age = 0;
        bool wanted = false;
        mesh::Anchor anchor;
        std::vector<float> last;  //!< its last visible output (16 floats)
        bool exact = true;        //!< `last` as render() computes it (not a visibility replay)
    };
    struct Layer;
    //! `object_vp`: per object, the camera's projection × view × the object's model.
    void paint_layer(std::size_t index, const scene::Camera& cam, const scene::Style& style,
                     const std::vector<glm::mat4>& object_vp, int width, int height,
                     bool continuing, bool exact = true);
    //! The G-buffers, then every layer's strokes (what render() and replay() share).
    void prepare(const scene::Camera& cam, const scene::Style& style, int width, int height,
                 bool continuing, bool exact);
    //! Per object (at least one per tree), vp × its model matrix (vp when it does not move).
    std::vector<glm::mat4> object_view_projections(const glm::mat4& vp) const;

    PainterlyStyle style_;
    std::uint64_t seed_;
    float radius_ = 1.0f;
    glm::vec3 center_{0.0f};
    std::vector<std::unique_ptr<mesh::ParticleTree>> trees_;  //!< per object (null: none)
    std::vector<glm::uvec3> triangles_;  //!< the mesh's (set_vertices refits the trees on them)
    std::vector<glm::mat4> models_;
    std::unique_ptr<gl::MeshBuffer> gpu_;
    gl::Program gbuffer_program_, blur_program_, march_program_;
    std::map<int, gl::Program> stroke_programs_;  //!< by brush
    std::unique_ptr<gl::Framebuffer> gbuffer_;
    std::unique_ptr<gl::Texture2D> blur_tmp_[2], blurred_[2];  //!< (colour·w, w), depth
    FrameTargets frame_;
    ObjectPoses poses_;
    std::vector<std::unique_ptr<Layer>> layers_;
    unsigned buffers_[3] = {0, 0, 0};  //!< stroke inputs, outputs, draw order
    unsigned vao_ = 0;                 //!< empty: the strokes' vertices come from their ids
    std::vector<PainterlyStats> stats_;
    std::vector<std::vector<StrokeRecord>> records_;
    std::vector<mesh::Anchor> scratch_;
    bool drawing_ = true;  //!< false while replay() runs (fading strokes' looks unused)
};

bool is_painterly_renderer(const std::string& shading);

}  // namespace depict::render
