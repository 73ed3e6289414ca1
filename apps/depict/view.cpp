// depict-view: an interactive window on the toon renderer (GLFW). Drag to orbit, scroll to
// dolly, keys 1-9 pick a built-in style, S saves a screenshot, R resets the view, Esc quits.
// --screenshot OUT.png renders one frame, saves it and exits (for scripts and tests).
// epoxy before GLFW, and GLFW without its own GL header.
#include <epoxy/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "depict/core/error.h"
#include "depict/gl/context.h"
#include "depict/image/io.h"
#include "depict/mesh/io.h"
#include "depict/render/toon/toon_renderer.h"
#include "depict/scene/camera_path.h"

namespace {
using namespace depict;

struct ViewState {
    scene::Camera base, cam;
    float yaw = 0.0f, pitch = 0.0f, dolly = 1.0f;
    bool dragging = false;
    double last_x = 0, last_y = 0;
    float radius = 1.0f;
    void update() {
        std::string spec = fmt::format("orbit:{},{}+dolly:{}", yaw, pitch, dolly);
        cam = scene::CameraPath::parse(spec).at(base, 1.0f, radius);
    }
};

int run(int argc, char** argv) {
    CLI::App app("depict-view: look at a mesh with the toon renderer", "depict-view");
    std::string mesh_path, style_name = "toon", size = "1024x768", screenshot;
    app.add_option("mesh", mesh_path, "Mesh file or builtin:NAME")->required();
    app.add_option("--style", style_name, "Style preset or file")->capture_default_str();
    app.add_option("--size", size, "Window size WxH")->capture_default_str();
    app.add_option("--screenshot", screenshot, "Render one frame to this PNG and exit");
    CLI11_PARSE(app, argc, argv);
    int w = 0, h = 0;
    if (std::sscanf(size.c_str(), "%dx%d", &w, &h) != 2 || w < 1 || h < 1 || w > 16384 || h > 16384)
        throw InputError("--size: expected WIDTHxHEIGHT, got '" + size + "'");

    // The viewer draws with the toon renderer: toon, Lambert and Phong styles (keys 1-9 cycle
    // through those presets); the others are rendered by `depict render`.
    auto shown_here = [](const scene::Style& s) {
        return s.shading == "toon" || s.shading == "lambert" || s.shading == "phong";
    };
    std::vector<std::string> styles;
    for (const auto& name : scene::builtin_style_names())
        if (shown_here(scene::load_style(name))) styles.push_back(name);
    scene::Style style = scene::load_style(style_name);
    if (!shown_here(style))
        throw InputError(style_name, 0,
                         "depict-view shows toon, lambert and phong styles; render a " +
                             style.shading + " style with `depict render`");
    render::ToonShading shading = render::toon_shading_from_style(style);
    mesh::TriangleMesh m = mesh::load_mesh(mesh_path);

    auto ctx = gl::Context::create_window(w, h, "depict-view — " + mesh_path);
    gl::MeshBuffer gpu(m);
    render::ToonRenderer renderer;
    ViewState view;
    view.radius = m.bounding_radius();
    view.base = scene::frame_model(m, float(w) / float(h));
    view.update();

    GLFWwindow* win = ctx->window();
    glfwSetWindowUserPointer(win, &view);
    glfwSetMouseButtonCallback(win, [](GLFWwindow* wnd, int button, int action, int) {
        auto* v = static_cast<ViewState*>(glfwGetWindowUserPointer(wnd));
        if (button == GLFW_MOUSE_BUTTON_LEFT) {
            v->dragging = action == GLFW_PRESS;
            glfwGetCursorPos(wnd, &v->last_x, &v->last_y);
        }
    });
    glfwSetCursorPosCallback(win, [](GLFWwindow* wnd, double x, double y) {
        auto* v = static_cast<ViewState*>(glfwGetWindowUserPointer(wnd));
        if (!v->dragging) return;
        v->yaw -= static_cast<float>(x - v->last_x) * 0.4f;
        v->pitch = glm::clamp(v->pitch + static_cast<float>(y - v->last_y) * 0.4f, -85.0f, 85.0f);
        v->last_x = x;
        v->last_y = y;
        v->update();
    });
    glfwSetScrollCallback(win, [](GLFWwindow* wnd, double, double dy) {
        auto* v = static_cast<ViewState*>(glfwGetWindowUserPointer(wnd));
        v->dolly = glm::clamp(v->dolly * static_cast<float>(dy > 0 ? 0.9 : 1.1), 0.05f, 20.0f);
        v->update();
    });

    int shot = 0;
    bool save = !screenshot.empty();
    while (!glfwWindowShouldClose(win)) {
        int fw = 0, fh = 0;
        glfwGetFramebufferSize(win, &fw, &fh);
        if (fw > 0 && fh > 0) {
            renderer.draw(gpu, view.cam, style, shading, fw, fh);
            glBindFramebuffer(GL_FRAMEBUFFER, 0);
            glEnable(GL_FRAMEBUFFER_SRGB);  // linear light to the sRGB window
            glBlitNamedFramebuffer(renderer.target().id(), 0, 0, 0, fw, fh, 0, 0, fw, fh,
                                   GL_COLOR_BUFFER_BIT, GL_NEAREST);
            glDisable(GL_FRAMEBUFFER_SRGB);
            if (save) {
                std::string out =
                    screenshot.empty() ? fmt::format("depict-view-{:03d}.png", shot++) : screenshot;
                image::write_png(out, renderer.target().read(0));
                std::printf("saved %s\n", out.c_str());
                save = false;
                if (!screenshot.empty()) break;
            }
            glfwSwapBuffers(win);
        }
        glfwWaitEvents();
        for (int k = 0; k < 9 && k < static_cast<int>(styles.size()); ++k)
            if (glfwGetKey(win, GLFW_KEY_1 + k) == GLFW_PRESS) {
                style = scene::load_style(styles[static_cast<std::size_t>(k)]);
                shading = render::toon_shading_from_style(style);
                glfwSetWindowTitle(win, ("depict-view — " + mesh_path + " — " +
                                         styles[static_cast<std::size_t>(k)])
                                            .c_str());
            }
        if (glfwGetKey(win, GLFW_KEY_S) == GLFW_PRESS) save = true;
        if (glfwGetKey(win, GLFW_KEY_R) == GLFW_PRESS) {
            view.yaw = view.pitch = 0.0f;
            view.dolly = 1.0f;
            view.update();
        }
        if (glfwGetKey(win, GLFW_KEY_ESCAPE) == GLFW_PRESS) glfwSetWindowShouldClose(win, 1);
    }
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    try {
        return run(argc, argv);
    } catch (const depict::InputError& e) {
        std::fprintf(stderr, "depict-view: error: %s\n", e.what());
        return 2;
    } catch (const depict::IoError& e) {
        std::fprintf(stderr, "depict-view: error: %s\n", e.what());
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "depict-view: error: %s\n", e.what());
        return 1;
    }
}
