// depict studio MESH [--style S]: one window drawing with every renderer, the style edited
// live from a panel generated from the style schema, hot-reloaded from its file, the camera
// driven by the mouse or along --camera-path, and every action also a script command.
// epoxy before GLFW, and GLFW without its own GL header.
#include <epoxy/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <fmt/format.h>
#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <map>
#include <memory>
#include <optional>

#include "../cli.h"
#include "canvas.h"
#include "canvas_view.h"
#include "depict/core/error.h"
#include "depict/core/file.h"
#include "depict/core/log.h"
#include "depict/gl/context.h"
#include "depict/image/io.h"
#include "depict/mesh/io.h"
#include "depict/render/lines/lines.h"
#include "palette_view.h"
#include "panel.h"
#include "pattern_view.h"
#include "picture_texture.h"
#include "script.h"
#include "session.h"
#include "watch.h"
#include "widgets.h"

namespace depict::cli {
namespace fs = std::filesystem;
using nlohmann::json;
using Clock = std::chrono::steady_clock;

namespace {

constexpr float kPanelWidth = 400.0f;

struct StudioOptions {
    std::string mesh, style = "toon", size = "800x600", window, script, exec;
    CameraOptions camera;
    MeshInputOptions mesh_input;
    int samples = 0;
    float crease = 0.0f;
    std::string lights = "style", color;  //!< as render's --lights, --color
};

// The window's pixels as an image (a screenshot with the UI).
image::Image read_window(int w, int h) {
    std::vector<unsigned char> px(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadBuffer(GL_BACK);
    glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
    image::Image img(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const unsigned char* p = &px[(static_cast<std::size_t>(h - 1 - y) * w + x) * 4];
            img.at(x, y) = glm::vec4(image::srgb8_to_linear(p[0]), image::srgb8_to_linear(p[1]),
                                     image::srgb8_to_linear(p[2]), 1.0f);
        }
    return img;
}

double median(std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

// Runs the script one command at a time; commands that need frames to pass (wait-frames,
// wait-reload, screenshot with the UI, record, bench) hold the script until they are done.
struct ScriptRunner {
    std::vector<studio::Command> commands;
    std::size_t next = 0;
    int wait_frames = 0;
    int reloads_before = -1;
    Clock::time_point reload_deadline;
    std::string ui_shot;
    std::string record_prefix;
    int record_left = 0, record_index = 0;
    std::string bench_out;
    int bench_left = 0;
    std::vector<double> bench_engine, bench_frame, bench_gpu;
    std::map<std::string, bool> shown = {{"ui", true},       {"style", true},   {"camera", false},
                                         {"timeline", true}, {"figures", true}, {"capture", false},
                                         {"canvas", true}};
    std::map<std::string, bool> changed;  // sections whose open state a command set
    bool quit = false;
    bool done() const { return next >= commands.size(); }
};

// The window's frame times while a tool worked off its thread: count, mean, p95, max.
void add_busy_frames(json& j, const std::vector<double>& frames) {
    std::vector<double> sorted = frames;
    std::sort(sorted.begin(), sorted.end());
    double mean = 0;
    for (double x : sorted) mean += x / static_cast<double>(sorted.size());
    j["busy_frames"] = sorted.size();
    j["busy_frame_ms_mean"] = mean;
    j["busy_frame_ms_p95"] = sorted.empty() ? 0.0 : sorted[(sorted.size() * 95) / 100];
    j["busy_frame_ms_max"] = sorted.empty() ? 0.0 : sorted.back();
}

json figures(const studio::Session& s, double frame_ms) {
    const render::FrameStats& st = s.stats();
    json layers = json::array();
    for (const auto& l : st.painterly)
        layers.push_back({{"strokes", l.drawn},
                          {"anchors", l.anchors},
                          {"appeared", l.appeared},
                          {"disappeared", l.disappeared}});
    json sliding = json::array();
    if (st.tracked)
        for (std::size_t k = 0; k < st.step.tracked.size(); ++k)
            sliding.push_back({{"object", k},
                               {"tracked_mean", st.step.tracked[k].mean},
                               {"shower_door_mean", st.step.screen[k].mean}});
    return {{"renderer", s.style().shading},
            {"frame", s.frame()},
            {"frames", s.frames()},
            {"size", {s.width(), s.height()}},
            {"triangles", s.triangles()},
            {"render_cpu_ms", s.cpu_ms},
            {"render_gpu_ms", s.gpu_ms},
            {"window_frame_ms", frame_ms},
            {"draws", s.draws},
            {"painterly_layers", layers},
            {"sliding", sliding},
            {"line_strokes", st.line_strokes},
            {"error", s.error()},
            {"style_revision", s.style_revision()},
            {"reloads", s.reloads()},
            {"style_file", s.style_file()},
            {"camera",
             {{"yaw", s.offsets().yaw},
              {"pitch", s.offsets().pitch},
              {"dolly", s.offsets().dolly},
              {"roll", s.offsets().roll}}},
            {"style", s.document()}};
}

// One command; false: it holds the script (call again next frame).
// What the window holds: a 3D scene (a mesh opened), a canvas (a drawing opened, or lines sent
// from the scene), or both; which one is shown.
struct Views {
    std::unique_ptr<studio::Session> scene;
    std::unique_ptr<studio::Canvas> canvas;
    studio::CanvasView canvas_view;
    bool canvas_shown = false;
    std::unique_ptr<studio::PaletteTool> palette;  // a picture opened: the palette tool
    studio::PaletteView palette_view;
    bool palette_shown = false;
    std::unique_ptr<studio::PatternTool> pattern;  // stroke patterns by example
    studio::PatternView pattern_view;
    bool pattern_shown = false;
    //! Wakes the window from a worker's thread (set once the window exists).
    std::function<void()> wake;
    void open_canvas(drawing::Drawing d, std::string name) {
        canvas = std::make_unique<studio::Canvas>(std::move(d), std::move(name));
        canvas->on_ready(wake);
    }
    void show(const std::string& mode) {
        canvas_shown = mode == "canvas";
        palette_shown = mode == "palette";
        pattern_shown = mode == "pattern";
    }
    //! The pattern tool, opened on the canvas's drawing (or an empty reference to draw).
    studio::PatternTool& pattern_tool() {
        if (!pattern) {
            drawing::Drawing d;
            d.width = 400, d.height = 300;
            std::string name = "a reference drawn here";
            if (canvas) d = canvas->drawing(), name = canvas->name();
            pattern = std::make_unique<studio::PatternTool>(std::move(d), name);
        }
        return *pattern;
    }
};

bool execute_scene(studio::Session& s, ScriptRunner& r, const studio::Command& c, double frame_ms);

// One command; false: it holds the script (call again next frame).
bool execute(Views& v, ScriptRunner& r, const studio::Command& c, double frame_ms) {
    auto fail = [&](const std::string& why) { throw InputError(c.source, c.line, why); };
    const std::string& n = c.name;
    if (n == "wait-frames") {
        if (r.wait_frames == 0) {
            r.wait_frames = std::stoi(c.args[0]);
            return false;
        }
        return --r.wait_frames == 0;
    }
    if (n == "show") {
        r.shown[c.args[0]] = c.args[1] == "on";
        r.changed[c.args[0]] = true;
        return true;
    }
    if (n == "quit") {
        r.quit = true;
        return true;
    }
    if (n == "mode") {
        const std::string& m = c.args[0];
        if (m == "canvas" && !v.canvas)
            fail("mode canvas: no drawing yet (open one, load one or send-lines)");
        if (m == "palette" && !v.palette) fail("mode palette: no picture yet (picture F)");
        if (m == "3d" && !v.scene) fail("mode 3d: no 3D scene (open a mesh)");
        if (m == "pattern") v.pattern_tool();
        v.show(m);
        return true;
    }
    if (studio::is_pattern_command(n) || (v.pattern_shown && (n == "undo" || n == "redo"))) {
        if (n == "reference" && !v.pattern)
            v.pattern =
                std::make_unique<studio::PatternTool>(studio::Canvas::read(c.args[0]), c.args[0]);
        else if (n == "undo" || n == "redo") {
            studio::PatternTool& t = v.pattern_tool();
            if (!(n == "undo" ? t.undo() : t.redo())) log::warn("{}: {}", c.where(), t.error());
        } else
            studio::execute_pattern(v.pattern_tool(), v.pattern_view, c);
        v.show("pattern");
        return true;
    }
    if (studio::is_palette_command(n) || (v.palette_shown && (n == "undo" || n == "redo"))) {
        if (n == "picture") {
            v.palette = std::make_unique<studio::PaletteTool>(studio::PaletteTool::read(c.args[0]),
                                                              c.args[0]);
            v.palette_view.uploaded = -1;
            v.palette_view.textures.clear();
        } else if (!v.palette) {
            fail(n + ": no picture yet (open one, or picture F)");
        } else if (n == "undo" || n == "redo") {
            if (!(n == "undo" ? v.palette->undo() : v.palette->redo()))
                log::warn("{}: {}", c.where(), v.palette->error());
        } else {
            studio::execute_palette(*v.palette, v.palette_view, c);
        }
        v.show("palette");
        return true;
    }
    if (n == "send-lines") {
        if (!v.scene) fail("send-lines: no 3D scene (open a mesh)");
        unsigned kinds =
            render::lines::kSilhouette | render::lines::kCrease | render::lines::kBorder;
        if (!c.args.empty()) {
            try {
                kinds = render::lines::parse_kinds(c.args[0]);
            } catch (const InputError& e) {
                fail(e.what());
            }
        }
        drawing::Drawing d = v.scene->lines_drawing(kinds);
        if (v.canvas)
            v.canvas->replace(std::move(d), "lines from the 3D view");
        else
            v.open_canvas(std::move(d), "lines from the 3D view");
        v.show("canvas");
        return true;
    }
    if (studio::is_canvas_command(n)) {
        if (!v.canvas && n == "load")
            v.open_canvas(studio::Canvas::read(c.args[0]), c.args[0]);
        else if (!v.canvas)
            fail(n + ": no drawing yet (open one, load one or send-lines)");
        else
            studio::execute_canvas(*v.canvas, v.canvas_view, c);
        v.show("canvas");
        return true;
    }
    if (v.palette_shown && n == "screenshot" && c.args.size() == 1) {
        // The palette tool's picture: the recoloured picture, as depict recolor writes it.
        if (std::filesystem::path(c.args[0]).extension() != ".png")
            fail(c.args[0] + ": a screenshot is a .png file");
        check_output_folder(c.args[0]);
        check_not_input(c.args[0]);
        v.palette->save_recolored(c.args[0]);
        return true;
    }
    if (v.palette_shown && n == "report") {
        check_output(c.args[0], {".json"}, "report");
        check_not_input(c.args[0]);
        const auto& res = v.palette->result();
        json j = {{"picture", v.palette->name()},
                  {"prototypes", res.extraction ? res.extraction->palette.prototypes.size() : 0},
                  {"edits", v.palette->edits()},
                  {"error", res.error},
                  {"recompute_ms", res.ms},
                  {"window_frame_ms", frame_ms}};
        add_busy_frames(j, v.palette_view.busy_frame_ms);
        write_file_atomic(c.args[0], j.dump(2) + "\n");
        return true;
    }
    if (v.canvas_shown && (n == "screenshot" && c.args.size() == 1)) {
        // The canvas's picture: its simplified drawing as depict simplify -o X.png draws it.
        const std::string& out = c.args[0];
        if (std::filesystem::path(out).extension() != ".png")
            fail(out + ": a screenshot is a .png file");
        check_output_folder(out);
        v.canvas->save(out);
        return true;
    }
    if (v.canvas_shown && n == "report") {
        check_output(c.args[0], {".json"}, "report");
        check_not_input(c.args[0]);
        json j = v.canvas->report();
        j["window_frame_ms"] = frame_ms;
        add_busy_frames(j, v.canvas_view.busy_frame_ms);
        write_file_atomic(c.args[0], j.dump(2) + "\n");
        return true;
    }
    if (n == "screenshot" && c.args.size() == 2) {
        if (std::filesystem::path(c.args[0]).extension() != ".png")
            fail(c.args[0] + ": a screenshot is a .png file");
        check_output_folder(c.args[0]);
        // Taken after this frame's UI is drawn, once the canvas shows its current result.
        if (r.ui_shot.empty() && !(v.canvas_shown && v.canvas && !v.canvas->settled()) &&
            !(v.palette_shown && v.palette && !v.palette->settled()) &&
            !(v.pattern_shown && v.pattern && !v.pattern->settled()))
            r.ui_shot = c.args[0];
        return false;
    }
    if (!v.scene) fail(n + ": no 3D scene here (open a mesh)");
    return execute_scene(*v.scene, r, c, frame_ms);
}

bool execute_scene(studio::Session& s, ScriptRunner& r, const studio::Command& c, double frame_ms) {
    auto fail = [&](const std::string& why) { throw InputError(c.source, c.line, why); };
    auto warn_if = [&](bool ok) {
        if (!ok) log::warn("{}: {}", c.where(), s.error());
    };
    const std::string& n = c.name;
    if (n == "set") {
        json value;
        try {
            value = json::parse(c.args[1]);
        } catch (const json::exception&) {
            value = c.args[1];  // a bare word: a string
        }
        warn_if(s.set(c.args[0], value));
    } else if (n == "unset") {
        warn_if(s.unset(c.args[0]));
    } else if (n == "renderer") {
        warn_if(s.switch_renderer(c.args[0]));
    } else if (n == "load-style") {
        warn_if(s.load_style(c.args[0]));
    } else if (n == "edit-style") {
        if (!s.edit_style(c.args[0])) fail(s.error());
    } else if (n == "save-style") {
        try {
            s.save_style(c.args[0]);
        } catch (const Error& e) {
            fail(e.what());
        }
    } else if (n == "camera") {
        for (const auto& m : c.args) {
            try {
                s.camera(m);
            } catch (const InputError& e) {
                fail(e.what());
            }
        }
    } else if (n == "light") {
        glm::vec3 d;
        std::sscanf(c.args[0].c_str(), "%f,%f,%f", &d.x, &d.y, &d.z);
        warn_if(s.light(d));
    } else if (n == "frame") {
        const int f = std::stoi(c.args[0]);
        if (f >= s.frames())
            fail(fmt::format("frame {}: the shot has {} frame(s) (--frames)", f, s.frames()));
        s.go_to(f);
    } else if (n == "play") {
        s.playing = true;
    } else if (n == "pause") {
        s.playing = false;
    } else if (n == "step") {
        const int k = c.args.empty() ? 1 : std::stoi(c.args[0]);
        for (int i = 0; i < k; ++i) {
            s.step();
            if (i + 1 < k) s.picture();  // each frame drawn: strokes age, patterns track
        }
    } else if (n == "wait-reload") {
        if (r.reloads_before < 0) {
            r.reloads_before = s.reloads();
            r.reload_deadline = Clock::now() + std::chrono::milliseconds(
                                                   c.args.empty() ? 5000 : std::stoi(c.args[0]));
            return false;
        }
        if (s.reloads() > r.reloads_before) {
            r.reloads_before = -1;
            return true;
        }
        if (Clock::now() > r.reload_deadline)
            throw Error(c.where() + ": wait-reload: the style file did not change in time");
        return false;
    } else if (n == "screenshot") {
        const std::string& out = c.args[0];
        if (fs::path(out).extension() != ".png") fail(out + ": a screenshot is a .png file");
        check_output_folder(out);
        image::write_png(out, s.picture());
        log::info("saved {}", out);
    } else if (n == "record") {
        if (r.record_left == 0 && r.record_prefix.empty()) {
            check_output_folder(c.args[0] + "_0000.png");
            r.record_prefix = c.args[0];
            r.record_left = std::stoi(c.args[1]);
            r.record_index = 0;
        }
        image::write_png(fmt::format("{}_{:04d}.png", r.record_prefix, r.record_index++),
                         s.picture());
        if (--r.record_left > 0) {
            s.step();
            return false;
        }
        r.record_prefix.clear();
    } else if (n == "report") {
        check_output(c.args[0], {".json"}, "report");
        check_not_input(c.args[0]);
        write_file_atomic(c.args[0], figures(s, frame_ms).dump(2) + "\n");
    } else if (n == "bench") {
        if (r.bench_left == 0 && r.bench_out.empty()) {
            check_output(c.args[1], {".json"}, "bench");
            r.bench_out = c.args[1];
            r.bench_left = std::stoi(c.args[0]) + 1;  // the first frame builds the renderer
            r.bench_engine.clear();
            r.bench_frame.clear();
            r.bench_gpu.clear();
            s.camera("orbit:0");  // a redraw of the same view, continuing the sequence
            return false;
        }
        if (r.bench_left-- <= std::stoi(c.args[0])) {
            r.bench_engine.push_back(s.cpu_ms);
            r.bench_frame.push_back(frame_ms);
            r.bench_gpu.push_back(s.gpu_ms);
        }
        if (r.bench_left > 0) {
            s.camera("orbit:0");
            return false;
        }
        const double engine = median(r.bench_engine), frame = median(r.bench_frame);
        write_file_atomic(r.bench_out, json({{"renderer", s.style().shading},
                                             {"size", {s.width(), s.height()}},
                                             {"frames", r.bench_engine.size()},
                                             {"engine_ms_median", engine},
                                             {"gpu_ms_median", median(r.bench_gpu)},
                                             {"studio_frame_ms_median", frame},
                                             {"ratio", engine > 0 ? frame / engine : 0.0}})
                                               .dump(2) +
                                           "\n");
        r.bench_out.clear();
    }
    return true;
}

int run_studio(const StudioOptions& given_options, const CLI::App& sub, const Common& common) {
    // A scene document: its meshes, a style per object and its shot (as depict render reads it).
    StudioOptions o = given_options;
    std::uint64_t seed = common.seed;
    std::optional<scene::SceneDocument> doc;
    if (o.mesh.rfind("builtin:", 0) != 0 && scene::is_scene_document(o.mesh)) {
        doc = scene::load_scene_document(o.mesh);
        adopt_scene_document(
            *doc, [&](const char* opt) { return given_option(sub, opt); }, o.size, seed, o.camera,
            o.camera.fps, o.lights, nullptr);
    }
    auto [width, height] = parse_size(o.size);
    o.camera.validate();
    int win_w = width + static_cast<int>(kPanelWidth), win_h = std::max(height, 720);
    if (!o.window.empty()) std::tie(win_w, win_h) = parse_size(o.window, "--window");

    // Every input checked before the window opens: the script, the style, the mesh.
    std::vector<studio::Command> commands;
    if (!o.script.empty()) commands = studio::parse_script(read_file(o.script, 1 << 20), o.script);
    for (auto& c : studio::parse_exec(o.exec)) commands.push_back(std::move(c));
    // A drawing opens the canvas; a mesh, the 3D view.
    Views views;
    const std::string ext = fs::path(o.mesh).extension().string();
    if (ext == ".svg" || ext == ".scap" || ext == ".jhf") {
        views.open_canvas(studio::Canvas::read(o.mesh), o.mesh);
        views.show("canvas");
    } else if (ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".PNG" || ext == ".JPG") {
        views.palette =
            std::make_unique<studio::PaletteTool>(studio::PaletteTool::read(o.mesh), o.mesh);
        views.show("palette");
    } else {
        // The styles: --style's, or the scene's; the options go into each style's document
        // too, so edits (which re-read it) and save-style keep them.
        std::vector<scene::Style> styles =
            run_styles(doc ? &*doc : nullptr, o.style, o.samples, o.color, "--", true);
        if (o.lights != "style" && o.lights != "file")
            throw InputError("--lights " + o.lights +
                             ": give style (the style's lights) or file (the mesh file's)");
        if (!(o.crease >= 0.0f && o.crease <= 180.0f))
            throw InputError("--crease-angle must be in [0, 180] degrees");
        mesh::TriangleMesh m = doc ? scene::load_scene_mesh(*doc, o.mesh_input.checked())
                                   : mesh::load_mesh(o.mesh, o.mesh_input.checked());
        if (o.lights == "file") {
            const std::vector<scene::Light> lights = scene::lights_from_file(m);
            for (auto& style : styles) {
                style.lights = lights;
                style.doc["lights"] = nlohmann::json::array();
                for (const auto& l : style.lights)
                    style.doc["lights"].push_back(scene::light_document(l));
            }
        }
        scene::StyleAssignment assignment = assign_scene_styles(doc ? &*doc : nullptr, m, styles);
        if (o.crease > 0.0f) {
            mesh::split_creases(m, o.crease);
            mesh::compute_vertex_normals(m);
        }
        studio::SessionSetup setup;
        setup.mesh_name = o.mesh;
        setup.style_source = o.style;
        setup.width = width;
        setup.height = height;
        setup.seed = seed;
        CameraOptions camera = o.camera;
        camera.adopt(m);  // --animation: its frames and keys
        setup.frames = camera.frames;
        setup.path = camera.camera_path();
        setup.objects = camera.object_animation(m);
        const float aspect = static_cast<float>(width) / static_cast<float>(height);
        setup.shot = camera.shot(m, aspect);
        setup.objects.file = setup.shot.animation;  // a deforming mesh's: its fitted models
        setup.base = setup.shot.base;
        if (doc)
            views.scene = std::make_unique<studio::Session>(std::move(m), std::move(assignment),
                                                            std::move(setup));
        else
            views.scene = std::make_unique<studio::Session>(
                std::move(m), std::move(assignment.styles.front()), std::move(setup));
    }

    std::unique_ptr<gl::Context> ctx;
    try {
        ctx = gl::Context::create_window(win_w, win_h, "depict studio — " + o.mesh);
    } catch (const GlError& e) {
        throw GlError(std::string(e.what()) +
                      ": depict studio needs a display (set DISPLAY, or run it under xvfb-run); "
                      "depict render draws the same pictures without one");
    }
    // The views' GL objects go before the context does, however the studio ends.
    struct ViewsGuard {
        Views& views;
        ~ViewsGuard() {
            if (views.canvas) views.canvas->on_ready(nullptr);
            views.scene.reset();
            views.canvas_view.picture.release();
            views.palette_view.textures.clear();
        }
    } views_guard{views};
    GLFWwindow* win = ctx->window();
    views.wake = [] { glfwPostEmptyEvent(); };
    if (views.canvas) views.canvas->on_ready(views.wake);
    glfwSwapInterval(commands.empty() ? 1 : 0);  // a script runs as fast as it can

    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;  // the studio writes nothing it was not asked to
    ImGui::StyleColorsDark();
    ImGui_ImplGlfw_InitForOpenGL(win, true);
    ImGui_ImplOpenGL3_Init("#version 410");
    struct ImGuiGuard {
        ~ImGuiGuard() {
            ImGui_ImplOpenGL3_Shutdown();
            ImGui_ImplGlfw_Shutdown();
            ImGui::DestroyContext();
        }
    } imgui_guard;

    studio::Session* const scene = views.scene.get();
    studio::PanelState panel;
    studio::FolderWatch watch;
    if (scene) watch.set_files(scene->watched_files());
    int watched_revision = scene ? scene->style_revision() : 0;
    studio::PictureTexture texture;
    int uploaded = -1;
    ScriptRunner script;
    script.commands = std::move(commands);
    double frame_ms = 0.0;
    std::string shot_name = "studio.png";
    std::string record_name = "studio_frames";
    int record_frames = 24;

    auto last_frame = Clock::now();
    long long frames_drawn = 0;
    while (!script.quit && !glfwWindowShouldClose(win)) {
        const auto t0 = Clock::now();
        const bool long_work =
            (views.palette && views.palette->busy()) || (views.pattern && views.pattern->busy());
        const bool working = long_work || (views.canvas && views.canvas->busy());
        const bool animating = scene && (scene->playing || scene->dirty());
        if (script.done() && !working && !animating) {
            glfwWaitEventsTimeout(0.05);  // idle: wake for the watcher
        } else if (working && !long_work && !animating) {
            // The canvas simplifies on every core for a tenth of a second or so: the window
            // draws on input, and when the worker wakes it with a preview or the result
            // (Canvas::on_ready), not on a timer that would take a core from the work.
            glfwWaitEventsTimeout(0.25);
        } else if (working && !animating) {
            // A tool works off this thread: at most 60 frames a second (at once on input), so
            // the window leaves the cores to the work.
            const double left = 1.0 / 60.0 - std::chrono::duration<double>(t0 - last_frame).count();
            if (left > 0.0)
                glfwWaitEventsTimeout(left);
            else
                glfwPollEvents();
        } else {
            glfwPollEvents();
        }
        last_frame = Clock::now();

        // Hot reload: the style file or a file it names changed on disk.
        if (scene) {
            if (watch.changed()) scene->reload();
            if (scene->style_revision() != watched_revision) {
                watch.set_files(scene->watched_files());
                watched_revision = scene->style_revision();
            }
        }

        // The script: as many commands as run without waiting.
        while (!script.done() && !script.quit) {
            const studio::Command& c = script.commands[script.next];
            bool finished = false;
            try {
                finished = execute(views, script, c, frame_ms);
            } catch (const InputError& e) {
                const std::string what = e.what();
                if (what.rfind(c.where(), 0) == 0) throw;
                throw InputError(c.source, c.line, c.name + ": " + what);
            }
            if (!finished) break;
            ++script.next;
        }

        ImGui_ImplOpenGL3_NewFrame();
        ImGui_ImplGlfw_NewFrame();
        ImGui::NewFrame();

        // The mouse on the picture: orbit, pan (right or middle), dolly (wheel), roll (shift),
        // the key light (ctrl).
        const bool on_canvas = views.canvas_shown && views.canvas;
        const bool on_palette = views.palette_shown && views.palette;
        const bool on_pattern = views.pattern_shown && views.pattern;
        const bool on_tool = on_canvas || on_palette || on_pattern;  // a 2D tool, not the 3D view
        if (!io.WantCaptureMouse && scene && !on_tool) {
            studio::Session& session = *scene;
            const ImVec2 d = io.MouseDelta;
            if (ImGui::IsMouseDragging(ImGuiMouseButton_Left, 0.0f) && (d.x != 0 || d.y != 0)) {
                if (io.KeyCtrl) {
                    glm::vec3 l = session.style().lights.front().vector;
                    const glm::mat4 rot =
                        glm::rotate(glm::mat4(1.0f), glm::radians(d.x * 0.5f), glm::vec3(0, 1, 0)) *
                        glm::rotate(glm::mat4(1.0f), glm::radians(d.y * 0.5f), glm::vec3(1, 0, 0));
                    l = glm::vec3(rot * glm::vec4(l, 0.0f));
                    session.light(l);
                } else if (io.KeyShift) {
                    session.camera(fmt::format("roll:{}", d.x * 0.3f));
                } else {
                    session.camera(fmt::format("orbit:{},{}", -d.x * 0.4f, d.y * 0.4f));
                }
            }
            if ((ImGui::IsMouseDragging(ImGuiMouseButton_Right, 0.0f) ||
                 ImGui::IsMouseDragging(ImGuiMouseButton_Middle, 0.0f)) &&
                (d.x != 0 || d.y != 0)) {
                const float k = 2.0f / static_cast<float>(session.height());
                session.camera(fmt::format("pan:{},{}", -d.x * k, d.y * k));
            }
            if (io.MouseWheel != 0.0f)
                session.camera(fmt::format("dolly:{}", io.MouseWheel > 0 ? 0.9f : 1.1f));
        }
        if (!io.WantCaptureKeyboard) {
            if (scene && !on_tool) {
                if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Space), false))
                    scene->playing = !scene->playing;
                if (ImGui::IsKeyPressed(GLFW_KEY_R, false)) scene->camera("reset");
                if (ImGui::IsKeyPressed(GLFW_KEY_RIGHT)) scene->step();
                if (ImGui::IsKeyPressed(GLFW_KEY_LEFT)) scene->go_to(scene->frame() - 1);
            }
            if (on_canvas && io.KeyCtrl && ImGui::IsKeyPressed(GLFW_KEY_Z, false))
                io.KeyShift ? views.canvas->redo() : views.canvas->undo();
            if (on_palette && io.KeyCtrl && ImGui::IsKeyPressed(GLFW_KEY_Z, false))
                io.KeyShift ? views.palette->redo() : views.palette->undo();
            if (on_pattern && io.KeyCtrl && ImGui::IsKeyPressed(GLFW_KEY_Z, false))
                io.KeyShift ? views.pattern->redo() : views.pattern->undo();
            if (ImGui::IsKeyPressed(GLFW_KEY_U, false)) script.shown["ui"] = !script.shown["ui"];
            if (ImGui::IsKeyPressed(GLFW_KEY_ESCAPE, false)) glfwSetWindowShouldClose(win, 1);
        }
        if (scene && scene->playing) scene->step();

        int fw = 0, fh = 0;
        glfwGetFramebufferSize(win, &fw, &fh);
        const bool show_ui = script.shown["ui"];
        const float area_w = static_cast<float>(fw) - (show_ui ? kPanelWidth : 0.0f);
        if (on_pattern) {
            // The reference with its elements, the target with the synthesised pattern.
            studio::draw_pattern(*views.pattern, views.pattern_view, ImGui::GetBackgroundDrawList(),
                                 ImVec2(0, 0), ImVec2(area_w, static_cast<float>(fh)),
                                 !io.WantCaptureMouse);
        } else if (on_palette) {
            // The picture and its recolouring (or the swatch, segmentation, scatter).
            studio::draw_palette(*views.palette, views.palette_view, ImGui::GetBackgroundDrawList(),
                                 ImVec2(0, 0), ImVec2(area_w, static_cast<float>(fh)));
        } else if (on_canvas) {
            // The drawing and its simplification, drawn as strokes.
            studio::draw_canvas(*views.canvas, views.canvas_view, ImGui::GetBackgroundDrawList(),
                                ImVec2(0, 0), ImVec2(area_w, static_cast<float>(fh)),
                                !io.WantCaptureMouse);
        } else if (scene) {
            // The picture: drawn by the engine when anything changed, shown fitted in the
            // area left of the panel.
            const image::Image& pic = scene->picture();
            if (scene->draws != uploaded) {
                texture.upload(pic);
                uploaded = scene->draws;
            }
            const float scale = std::min(area_w / static_cast<float>(pic.width()),
                                         static_cast<float>(fh) / static_cast<float>(pic.height()));
            const float iw = static_cast<float>(pic.width()) * std::max(scale, 0.01f);
            const float ih = static_cast<float>(pic.height()) * std::max(scale, 0.01f);
            const ImVec2 p0((area_w - iw) * 0.5f, (static_cast<float>(fh) - ih) * 0.5f);
            ImGui::GetBackgroundDrawList()->AddImage(
                reinterpret_cast<ImTextureID>(static_cast<std::intptr_t>(texture.id())), p0,
                ImVec2(p0.x + iw, p0.y + ih));
        }

        // A section opens or closes by the mouse, or by `show SECTION on|off`.
        auto header = [&](const char* label, const char* part) {
            if (script.changed[part]) {
                ImGui::SetNextItemOpen(script.shown[part]);
                script.changed[part] = false;
            }
            return ImGui::CollapsingHeader(label,
                                           script.shown[part] ? ImGuiTreeNodeFlags_DefaultOpen : 0);
        };
        if (show_ui) {
            ImGui::SetNextWindowPos(ImVec2(static_cast<float>(fw) - kPanelWidth, 0));
            ImGui::SetNextWindowSize(ImVec2(kPanelWidth, static_cast<float>(fh)));
            ImGui::Begin(
                "depict studio", nullptr,
                ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
            {
                // What is shown: the 3D view, the canvas, the palette tool, the pattern tool
                // (always there: it opens on the canvas's drawing, or an empty reference).
                bool first = true;
                auto radio = [&](const char* label, bool on, const char* mode) {
                    if (!first) ImGui::SameLine();
                    first = false;
                    if (ImGui::RadioButton(label, on)) {
                        if (std::string(mode) == "pattern") views.pattern_tool();
                        views.show(mode);
                    }
                };
                if (scene) radio("3D view", !on_tool, "3d");
                if (views.canvas) radio("canvas", on_canvas, "canvas");
                if (views.palette) radio("palette", on_palette, "palette");
                radio("patterns", on_pattern, "pattern");
            }
            if (scene && ImGui::Button("send lines to canvas")) {
                script.commands.push_back({"ui", 0, "send-lines", {}});
            }
            if (on_canvas && header("Canvas", "canvas"))
                studio::canvas_panel(*views.canvas, views.canvas_view, script.shown["figures"]);
            if (on_palette && header("Palette", "canvas"))
                studio::palette_panel(*views.palette, views.palette_view, script.shown["figures"]);
            if (on_pattern && header("Stroke patterns", "canvas"))
                studio::pattern_panel(*views.pattern, views.pattern_view, script.shown["figures"]);
            if (scene && !on_tool) {
                studio::Session& session = *scene;  // the 3D view's sections
                if (header("Style", "style")) studio::style_panel(session, panel);
                if (header("Camera and light", "camera")) {
                    const auto& off = session.offsets();
                    ImGui::Text("orbit %.1f, %.1f  dolly %.2f  roll %.1f", off.yaw, off.pitch,
                                off.dolly, off.roll);
                    ImGui::TextDisabled(
                        "drag: orbit, right drag: pan, wheel: dolly,\n"
                        "shift drag: roll, ctrl drag: the key light");
                    if (ImGui::Button("reset view")) session.camera("reset");
                    ImGui::SameLine();
                    bool ortho = session.orthographic();
                    if (ImGui::Checkbox("orthographic", &ortho))
                        session.camera(ortho ? "orthographic" : "perspective");
                    glm::vec3 l = session.style().lights.front().vector;
                    if (ImGui::DragFloat3("key light", &l.x, 0.01f)) session.light(l);
                }
                if (header("Timeline", "timeline")) {
                    if (ImGui::Button(session.playing ? "pause" : "play"))
                        session.playing = !session.playing;
                    ImGui::SameLine();
                    if (ImGui::Button("step")) session.step();
                    int f = session.frame();
                    if (session.frames() > 1 &&
                        ImGui::SliderInt("frame", &f, 0, session.frames() - 1))
                        session.go_to(f);
                    ImGui::Text("frame %d of %d", session.frame(), session.frames());
                }
                if (header("Figures", "figures")) {
                    ImGui::Text("render: %.2f ms CPU", session.cpu_ms);
                    if (session.gpu_ms >= 0) {
                        ImGui::SameLine();
                        ImGui::Text(", %.2f ms GPU", session.gpu_ms);
                    }
                    ImGui::Text("window frame: %.2f ms", frame_ms);
                    ImGui::Text("%zu triangles, %dx%d", session.triangles(), session.width(),
                                session.height());
                    const auto& st = session.stats();
                    for (std::size_t i = 0; i < st.painterly.size(); ++i)
                        ImGui::Text("layer %zu: %zu strokes (+%zu, -%zu)", i, st.painterly[i].drawn,
                                    st.painterly[i].appeared, st.painterly[i].disappeared);
                    if (st.tracked)
                        for (std::size_t k = 0; k < st.step.tracked.size(); ++k)
                            ImGui::Text("object %zu sliding: %.3f px (shower door %.3f)", k,
                                        st.step.tracked[k].mean, st.step.screen[k].mean);
                    if (st.line_strokes) ImGui::Text("%zu line strokes", st.line_strokes);
                }
                if (header("Capture", "capture")) {
                    ImGui::SetNextItemWidth(200);
                    ImGui::InputText("##shot", &shot_name);
                    ImGui::SameLine();
                    if (ImGui::Button("screenshot"))
                        script.commands.push_back({"ui", 0, "screenshot", {shot_name}});
                    ImGui::SameLine();
                    if (ImGui::Button("with UI"))
                        script.commands.push_back({"ui", 0, "screenshot", {shot_name, "ui"}});
                    ImGui::SetNextItemWidth(200);
                    ImGui::InputText("##record", &record_name);
                    ImGui::SameLine();
                    ImGui::SetNextItemWidth(60);
                    ImGui::InputInt("##n", &record_frames, 0);
                    record_frames = std::clamp(record_frames, 1, 100000);
                    ImGui::SameLine();
                    if (ImGui::Button("record"))
                        script.commands.push_back(
                            {"ui", 0, "record", {record_name, std::to_string(record_frames)}});
                }
            }
            ImGui::End();
        }
        ImGui::Render();
        glViewport(0, 0, fw, fh);
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        glClearColor(studio::kWindowBackground.x, studio::kWindowBackground.y,
                     studio::kWindowBackground.z, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
        if (!script.ui_shot.empty()) {
            image::write_png(script.ui_shot, read_window(fw, fh));
            log::info("saved {}", script.ui_shot);
            script.ui_shot.clear();
            ++script.next;  // the screenshot command is done
        }
        glfwSwapBuffers(win);
        frame_ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
        // The palette being recomputed off this thread: how long the window's frames take
        // meanwhile (the report's busy_frame_ms; the UI must stay live).
        if (views.palette_shown && views.palette && views.palette->busy())
            views.palette_view.busy_frame_ms.push_back(frame_ms);
        // The canvas's window draws on input and on the worker's results, not on a timer: what
        // counts is how long such a frame takes, from waking to the swap (the window's first
        // frame, which builds the font atlas and the GL programs, left out).
        if (views.canvas_shown && views.canvas && views.canvas->busy() && frames_drawn > 0)
            views.canvas_view.busy_frame_ms.push_back(
                std::chrono::duration<double, std::milli>(Clock::now() - last_frame).count());
        ++frames_drawn;
    }
    return 0;
}

}  // namespace

Verb add_studio(CLI::App& app, Common& common) {
    auto o = std::make_shared<StudioOptions>();
    CLI::App* sub = app.add_subcommand(
        "studio",
        "Design a style live: every renderer in a window, its style edited from a panel, "
        "hot-reloaded from its file, scriptable (GLFW + Dear ImGui; needs a display)");
    sub->add_option("input", o->mesh,
                    "A mesh or a scene document (as depict render reads, or "
                    "builtin:sphere|torus|cube|pair|terrain) "
                    "for the 3D view, a drawing (.svg, .scap, .jhf) for the canvas, or a picture "
                    "(.png, .jpg) for the palette tool")
        ->required();
    sub->add_option("--style", o->style, style_option_help())->capture_default_str();
    sub->add_option("--size", o->size, "Picture size WIDTHxHEIGHT (as depict render --size)")
        ->capture_default_str();
    sub->add_option("--window", o->window, "Window size WIDTHxHEIGHT (default: picture + panel)");
    o->camera.add_to(*sub);
    o->mesh_input.add_to(*sub);
    sub->add_option("--crease-angle", o->crease, "As depict render --crease-angle");
    sub->add_option("--samples", o->samples, "Antialiasing samples (1, 2, 4, 8, 16)");
    sub->add_option("--lights", o->lights,
                    "Which lights: style (the style's) or file (the mesh file's directional, "
                    "point and spot lights, kept in the style document)")
        ->capture_default_str();
    sub->add_option("--color", o->color,
                    "Where the surface colour comes from: style, material or tint (the style's "
                    "\"color\")");
    sub->add_option("--script", o->script, "Run the studio commands in this file");
    sub->add_option("--exec", o->exec, "Run these studio commands, separated by ';'");
    add_common(*sub, common, true);
    return {sub, [o, sub, &common]() { return run_studio(*o, *sub, common); }};
}

}  // namespace depict::cli
