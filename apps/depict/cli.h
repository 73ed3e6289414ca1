#pragma once
//! \file Shared pieces of the `depict` command line: the verb registry, option helpers, the
//! error-to-exit-code mapping, and the --json report.

#include <CLI/CLI.hpp>
#include <filesystem>
#include <functional>
#include <glm/vec3.hpp>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "depict/drawing/raster.h"
#include "depict/drawing/svg.h"
#include "depict/mesh/io.h"
#include "depict/mesh/mesh.h"
#include "depict/scene/animation.h"
#include "depict/scene/camera.h"
#include "depict/scene/camera_path.h"
#include "depict/scene/object_motion.h"
#include "depict/scene/scene_document.h"
#include "depict/scene/shot.h"

namespace depict::cli {

//! \brief Options every verb has.
struct Common {
    bool quiet = false, verbose = false, json = false;
    std::uint64_t seed = 1;
    int threads = 0;  //!< worker threads (0: all the machine has); results do not depend on it
};

//! \brief A verb adds its sub-command to `app` and returns the function that runs it after
//! parsing (one file per verb: cmd_<verb>.cpp).
using Runner = std::function<int()>;
struct Verb {
    CLI::App* sub;
    Runner run;
};

Verb add_color(CLI::App& app, Common& common);
Verb add_render(CLI::App& app, Common& common);
Verb add_demo(CLI::App& app, Common& common);
Verb add_toon_texture(CLI::App& app, Common& common);
Verb add_draw(CLI::App& app, Common& common);
Verb add_lines(CLI::App& app, Common& common);
Verb add_simplify(CLI::App& app, Common& common);
Verb add_oversketch(CLI::App& app, Common& common);
Verb add_palette(CLI::App& app, Common& common);
Verb add_recolor(CLI::App& app, Common& common);
Verb add_analyze(CLI::App& app, Common& common);
Verb add_synth(CLI::App& app, Common& common);
Verb add_styles(CLI::App& app, Common& common);
Verb add_batch(CLI::App& app, Common& common);
//! \brief `depict studio` (studio/studio.cpp; without GLFW and Dear ImGui, a verb that says so).
Verb add_studio(CLI::App& app, Common& common);

//! \brief Run the command line `args` (without the program name). Returns the exit code:
//! 0 ok, 2 bad input or usage, 1 internal error. Prints errors as
//! `depict: error: FILE:LINE: reason`.
int run(const std::vector<std::string>& args);

//! \brief Parse "WxH" (each 1..16384). \throw InputError.
std::pair<int, int> parse_size(const std::string& s, const char* option = "--size");

//! \brief OUT.png for one frame, OUT_0000.png … for several.
std::string frame_path(const std::filesystem::path& out, int i, int n);

//! \brief Parse --view X,Y,Z (a direction toward the model). \throw InputError.
glm::vec3 parse_view(const std::string& s);

//! \brief Objects moving over the frames: the file's keys (--animation), then --object-motion.
struct ObjectAnimation {
    scene::ObjectMotion motion;
    std::shared_ptr<const scene::FileAnimation> file;
    std::vector<glm::vec3> centres;  //!< per object, its bounding-box centre
    float radius = 1.0f;
    bool empty() const { return motion.empty() && !file; }
    //! \brief The objects' model matrices at frame i of n (empty when nothing moves).
    std::vector<glm::mat4> at_frame(int i, int n) const;
};

//! \brief The camera options of the verbs that look at a mesh (render, lines, the studio).
struct CameraOptions {
    int frames = 1;
    //! --animation NAME|INDEX: the file's keyframe animation to play, at `fps` frames a second
    //! (render's --fps, which also sets a video's rate).
    std::string animation;
    double fps = 24.0;
    //! --animation-start: the animation's time (seconds) at frame 0.
    double animation_start = 0.0;
    std::shared_ptr<const scene::FileAnimation> file_animation;  //!< set by adopt()
    CLI::Option* frames_option = nullptr;
    bool frames_given = false;  //!< frames is the count even with an animation (Python)
    std::string path, view, object_motion;
    float fov = 35.0f;
    //! --camera NAME|INDEX: a camera the mesh file defines, instead of the automatic framing.
    std::string camera;
    //! --orthographic: the automatic framing with parallel rays (no --fov).
    bool orthographic = false;
    //! A camera given by its pose (Python's camera={"eye", "direction", "up", "fov"}: the
    //! Blender add-on's active camera), its clip planes from the model as a file camera's.
    std::optional<mesh::FileCamera> pose;
    CLI::Option* view_option = nullptr;  //!< to tell a given --view or --fov from the default
    CLI::Option* fov_option = nullptr;

    //! \brief Add --frames, --camera-path, --object-motion, --view, --fov, --camera,
    //! --orthographic, --animation (and --fps unless the verb has its own) to a sub-command.
    void add_to(CLI::App& sub, bool with_fps = true);
    //! \brief Take `mesh`'s animation named by --animation (and, without --frames, as many
    //! frames as it lasts). \throw InputError for an animation the file does not have.
    void adopt(const mesh::TriangleMesh& mesh);
    //! \brief \throw InputError for --frames or --fov out of range, --fov or --camera beside
    //! --orthographic, or a malformed --object-motion (its object ids are checked by
    //! object_animation).
    void validate() const;
    //! \brief --object-motion for `mesh`. \throw InputError for an object it does not have.
    ObjectAnimation object_animation(const mesh::TriangleMesh& mesh) const;
    //! \brief The camera path: orbit:360 by default when there are several frames and nothing
    //! else moves (no --object-motion, and `other_motion` false: e.g. a moving light).
    scene::CameraPath camera_path(bool other_motion = false) const;
    //! \brief The camera at time 0: the file's camera named by --camera, or one framing
    //! `mesh` from --view (or the default direction), perspective or --orthographic.
    //! \throw InputError for a --camera the file does not define (the message lists those it
    //! does).
    scene::Camera base(const mesh::TriangleMesh& mesh, float aspect) const;
    //! \brief The whole shot: the camera path from base(), the objects' motion, the lights
    //! turning `light_orbit_deg` by the end. \throw InputError as object_animation.
    scene::Shot shot(const mesh::TriangleMesh& mesh, float aspect,
                     float light_orbit_deg = 0.0f) const;
};

//! \brief Whether the command line gave `sub` the option `name` ("--size"; false for one the
//! verb does not have).
bool given_option(const CLI::App& sub, const char* name);

//! \brief A scene document's values for the options not `given` ("--size": whether the run
//! gave it) (an option on the
//! command line replaces the document's value; camera options — --camera, --view, --fov,
//! --orthographic — replace its whole camera): the size, seed, camera, frames, fps, lights and
//! (render) the frame range. \throw InputError when --style is given (the document gives the
//! styles).
void adopt_scene_document(const scene::SceneDocument& d,
                          const std::function<bool(const char*)>& given, std::string& size,
                          std::uint64_t& seed, CameraOptions& camera, double& fps,
                          std::string& lights, std::string* frame_range);

//! \brief The styles of a run, loaded and checked: `style` (a preset or file), or the scene
//! document's in its order, each with `samples` (0: its own) and `color` ("": its own) and,
//! in a scene, the one background (the document's, else its default style's). `in_documents`:
//! written into each style's document too (the studio re-reads it on every edit). `dashes`
//! prefixes the option names in messages ("--" on the command line, "" in Python).
//! \throw InputError (a scene style's naming "styles.NAME").
std::vector<scene::Style> run_styles(const scene::SceneDocument* doc, const std::string& style,
                                     int samples, const std::string& color, const char* dashes,
                                     bool in_documents);
//! \brief render::check_style for style `i` of a run: the scene document's `styles[i]` (its
//! errors then name the document and "styles.NAME"), or --style's (`doc` null).
void check_scene_style(const scene::SceneDocument* doc, std::size_t i, const scene::Style& style);
//! \brief Which style draws each object of `mesh`: the document's assignment with `styles`
//! (the document's styles in its order, adjusted by the run's options) in place of its own, or
//! `styles[0]` for every object without a document. \throw InputError as assign_styles.
scene::StyleAssignment assign_scene_styles(const scene::SceneDocument* doc,
                                           const mesh::TriangleMesh& mesh,
                                           const std::vector<scene::Style>& styles);

//! \brief "0 'name' perspective 40.1°": a camera of the file as --camera's messages list it.
std::string describe_camera(const mesh::FileCamera& camera, std::size_t index);

//! \brief What reading the input mesh may cost (render, lines): --max-triangles, --mesh-timeout.
struct MeshInputOptions {
    mesh::MeshLimits limits;
    long long max_triangles = static_cast<long long>(mesh::MeshLimits{}.max_triangles);
    void add_to(CLI::App& sub);
    //! \brief The limits, checked. \throw InputError for a value out of range.
    mesh::MeshLimits checked() const;
};

//! \brief \throw InputError when `path`'s folder does not exist.
void check_output_folder(const std::string& path);

//! \brief \throw InputError unless `path` (when not empty) ends in one of `extensions` (`what`
//! names it in the message), or when its folder does not exist.
void check_output(const std::string& path, std::initializer_list<const char*> extensions,
                  const char* what);

//! \brief \throw InputError unless `path` ends in .svg or .png (`what` names it in the message),
//! or its folder does not exist.
void check_drawing_output(const std::string& path, const char* what = "output");

//! \brief Read a drawing to analyse: .svg (fill-only shapes kept as their outlines) or .scap.
//! \throw InputError naming the file.
drawing::Drawing read_drawing_input(const std::string& path);

//! \brief Write a drawing as SVG or, for .png, rasterised with cairo.
void write_drawing(const std::string& path, const drawing::Drawing& d,
                   drawing::WidthStyle style = drawing::WidthStyle::Stroke,
                   const drawing::RasterOptions& raster = {});

//! \brief Add --quiet, --verbose, --json, --seed to a sub-command.
void add_common(CLI::App& sub, Common& common, bool with_seed = false);

//! \brief "A built-in style (toon, lambert, …) or a style JSON file": --style's help.
std::string style_option_help();

//! \brief Print the machine-readable report on stdout.
void print_json(const nlohmann::json& report);

//! \brief Quote a command-line argument for display (shell-safe).
std::string shell_quote(const std::string& s);
std::string command_line(const std::vector<std::string>& args);

}  // namespace depict::cli
