#pragma once
//! \file The studio's state without its window: a mesh, the style being edited (its JSON
//! document, the last good style and the last error), the camera, the timeline and the
//! picture, drawn by the same render::StyleRenderer as `depict render`. Every GUI action is a
//! call here, and every call is a script command (script.h), so a test replays any workflow.

#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "../cli.h"
#include "depict/drawing/drawing.h"
#include "depict/image/image.h"
#include "depict/mesh/mesh.h"
#include "depict/render/scene_renderer.h"
#include "depict/render/style_renderer.h"
#include "depict/scene/camera.h"
#include "depict/scene/camera_path.h"
#include "depict/scene/scene_document.h"
#include "depict/scene/style.h"

namespace depict::studio {

//! \brief What a session starts from: the `depict render` options it shares.
struct SessionSetup {
    std::string mesh_name;     //!< for titles and reports
    std::string style_source;  //!< a preset name or a file
    int width = 800, height = 600;
    std::uint64_t seed = 1;
    int frames = 1;
    scene::CameraPath path;
    cli::ObjectAnimation objects;
    scene::Camera base;
    //! The CLI's shot (for a file camera that follows the file's animation: base_at).
    scene::Shot shot;
};

//! \brief The interactive camera: offsets from the framed view (all zero: the CLI's camera).
struct CameraOffsets {
    float yaw = 0, pitch = 0, dolly = 1, pan_x = 0, pan_y = 0, roll = 0;
    bool identity() const {
        return yaw == 0 && pitch == 0 && dolly == 1 && pan_x == 0 && pan_y == 0 && roll == 0;
    }
};

class Session {
  public:
    Session(mesh::TriangleMesh mesh, scene::Style style, SessionSetup setup);
    //! \brief A scene document's objects, each in its style (render/scene_renderer.h): the
    //! style panel edits one of them at a time (edit_style), the picture is the composite
    //! `depict render scene.json` draws.
    Session(mesh::TriangleMesh mesh, scene::StyleAssignment styles, SessionSetup setup);
    ~Session();

    // [SECTION] Scene styles
    //! \brief The scene's style names (one, "style", without a scene document).
    const std::vector<std::string>& style_names() const { return assignment_.style_names; }
    //! \brief Which of them the style calls below edit.
    std::size_t edited_style() const { return current_; }
    //! \brief Edit the scene's style `name` from now on (its renderer keeps its state). False,
    //! with error(), for a name the scene does not have.
    bool edit_style(const std::string& name);

    // [SECTION] Style
    //! \brief Set the parameter at `path` ("painterly.layers[0].epsilon", "style." optional) to
    //! `value`. The edited document is read as `depict render` reads it; a bad value keeps the
    //! last good style and error() says why. Returns whether it was applied.
    bool set(const std::string& path, const nlohmann::json& value);
    //! \brief Change the renderer, dropping the keys only the old one reads.
    bool switch_renderer(const std::string& renderer);
    //! \brief Remove the key at `path` (its default applies again).
    bool unset(const std::string& path);
    //! \brief Replace the style: a preset name or a JSON file (watched from now on).
    bool load_style(const std::string& name_or_file);
    //! \brief Read the style file again (hot reload). False, with error(), when it is bad.
    bool reload();
    //! \brief Write the document as a style file that `depict render --style` reads back to the
    //! same style. \throw InputError / IoError.
    void save_style(const std::string& file);
    const nlohmann::json& document() const { return style_.doc; }
    const scene::Style& style() const { return style_; }
    const std::string& error() const { return error_; }
    //! \brief The style's file ("" for a preset).
    const std::string& style_file() const { return style_file_; }
    //! \brief Files whose change must reload the style: the style file and those it names.
    std::vector<std::filesystem::path> watched_files() const;
    //! \brief Each change of style (applied or not) counts one.
    int style_revision() const { return revision_; }
    int reloads() const { return reloads_; }

    // [SECTION] Camera
    //! \brief Move the camera: orbit:YAW[,PITCH] pan:DX,DY dolly:F roll:DEG (relative), reset;
    //! or change its projection: orthographic, perspective (the target keeps its size in the
    //! picture). \throw InputError for a malformed move.
    void camera(const std::string& move);
    const CameraOffsets& offsets() const { return offsets_; }
    bool orthographic() const { return camera_at(frame_).orthographic; }
    //! \brief The key light's direction (camera space).
    bool light(const glm::vec3& direction);

    //! \brief The mesh's lines seen from the current camera and frame, as a drawing of the
    //! picture's size (strokes in categories per object, with their nature).
    drawing::Drawing lines_drawing(unsigned kinds) const;

    // [SECTION] Timeline
    int frame() const { return frame_; }
    int frames() const { return setup_.frames; }
    //! \brief Show frame i (clamped): the camera path and object motions at its time, and
    //! stateful renderers replayed from frame 0 when it is not the next frame.
    void go_to(int i);
    //! \brief The next frame (playing: back to 0 after the last).
    void step();
    bool playing = false;

    // [SECTION] Picture
    //! \brief The current picture, drawn now if anything changed.
    const image::Image& picture();
    //! \brief Whether picture() would draw.
    bool dirty() const { return dirty_; }
    const render::FrameStats& stats() const;
    std::size_t triangles() const { return mesh_.triangle_count(); }
    int width() const { return setup_.width; }
    int height() const { return setup_.height; }
    const SessionSetup& setup() const { return setup_; }
    //! \brief The last draw's times: CPU (the whole frame call) and GPU (timer query; < 0
    //! when the driver has none), milliseconds.
    double cpu_ms = 0, gpu_ms = -1;
    //! \brief Frames drawn in all.
    int draws = 0;

  private:
    //! Make a style, check it, and take it (or keep the last good one and the error).
    bool adopt(const std::function<scene::Style()>& make, const std::string& what);
    bool apply(nlohmann::json doc, const std::string& file, const std::string& what);
    scene::Camera camera_at(int i) const;
    void draw_frame(int i);

    mesh::TriangleMesh mesh_;
    scene::Style style_;
    SessionSetup setup_;
    std::string style_file_, error_;
    std::unique_ptr<render::StyleRenderer> renderer_;  // the edited style's
    // A scene's styles: each style's document and file kept while another is edited, and its
    // renderer (others_[current_] is null: renderer_ draws it), and the coverage.
    scene::StyleAssignment assignment_;
    std::vector<std::string> style_files_;
    std::size_t current_ = 0;
    std::vector<std::unique_ptr<render::StyleRenderer>> others_;
    std::unique_ptr<render::CoverageRenderer> coverage_;
    bool composited() const {
        return assignment_.styles.size() > 1 || assignment_.groups.size() > 1;
    }
    //! The scene's renderers (the edited one included) restarted, created where missing;
    //! returns whether one was created.
    bool ensure_renderers();
    void restart_all();
    CameraOffsets offsets_;
    std::optional<bool> orthographic_;  //!< the projection chosen here (none: the shot's own)
    image::Image picture_;
    int frame_ = 0;
    int drawn_ = -1;        // the frame the renderer's state is at (-1: none yet)
    bool in_step_ = false;  // the renderer's state is the CLI's sequence 0..drawn_
    bool dirty_ = true;
    bool live_ = false;  // the next draw continues the sequence with a moved camera
    int revision_ = 0, reloads_ = 0;
    unsigned query_ = 0;
};

//! \brief "a.b[2].c" → the JSON pointer "/a/b/2/c". \throw InputError for a malformed path.
nlohmann::json::json_pointer pointer_of(const std::string& path);

}  // namespace depict::studio
