#include "depict/gl/context.h"

#include <epoxy/egl.h>
#include <epoxy/gl.h>

#include <cstdlib>
#include <cstring>
#include <mutex>
#include <vector>

#ifdef DEPICT_HAVE_GLFW
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#endif

#include "depict/core/error.h"
#include "depict/core/log.h"

namespace depict::gl {
namespace {

std::string egl_error_name(EGLint e) {
    switch (e) {
        case EGL_SUCCESS:
            return "EGL_SUCCESS";
        case EGL_NOT_INITIALIZED:
            return "EGL_NOT_INITIALIZED";
        case EGL_BAD_ACCESS:
            return "EGL_BAD_ACCESS";
        case EGL_BAD_ALLOC:
            return "EGL_BAD_ALLOC";
        case EGL_BAD_ATTRIBUTE:
            return "EGL_BAD_ATTRIBUTE";
        case EGL_BAD_CONFIG:
            return "EGL_BAD_CONFIG";
        case EGL_BAD_CONTEXT:
            return "EGL_BAD_CONTEXT";
        case EGL_BAD_DISPLAY:
            return "EGL_BAD_DISPLAY";
        case EGL_BAD_MATCH:
            return "EGL_BAD_MATCH";
        case EGL_BAD_PARAMETER:
            return "EGL_BAD_PARAMETER";
        case EGL_BAD_SURFACE:
            return "EGL_BAD_SURFACE";
        default:
            return "EGL error " + std::to_string(e);
    }
}

struct Candidate {
    EGLDisplay display;
    std::string name;
};

bool has_client_extension(const char* ext) { return epoxy_has_egl_extension(EGL_NO_DISPLAY, ext); }

std::vector<EGLDeviceEXT> devices() {
    std::vector<EGLDeviceEXT> out;
    if (!has_client_extension("EGL_EXT_device_enumeration") &&
        !has_client_extension("EGL_EXT_device_base"))
        return out;
    EGLint n = 0;
    if (!eglQueryDevicesEXT(0, nullptr, &n) || n <= 0) return out;
    out.resize(static_cast<std::size_t>(n));
    eglQueryDevicesEXT(n, out.data(), &n);
    out.resize(static_cast<std::size_t>(n));
    return out;
}

bool is_software(EGLDeviceEXT d) {
    const char* ext = eglQueryDeviceStringEXT(d, EGL_EXTENSIONS);
    return ext && std::strstr(ext, "EGL_MESA_device_software");
}

EGLDisplay device_display(bool hardware) {
    if (!has_client_extension("EGL_EXT_platform_device")) return EGL_NO_DISPLAY;
    for (EGLDeviceEXT d : devices()) {
        if (hardware && is_software(d)) continue;
        EGLDisplay dpy = eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, d, nullptr);
        if (dpy != EGL_NO_DISPLAY) return dpy;
    }
    return EGL_NO_DISPLAY;
}

EGLDisplay surfaceless_display() {
    if (!has_client_extension("EGL_MESA_platform_surfaceless")) return EGL_NO_DISPLAY;
    return eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
}

void debug_callback(GLenum, GLenum type, GLuint, GLenum severity, GLsizei, const GLchar* msg,
                    const void*) {
    if (severity == GL_DEBUG_SEVERITY_NOTIFICATION) return;
    log::verbose("gl: {}{}", type == GL_DEBUG_TYPE_ERROR ? "error: " : "", msg);
}

}  // namespace

std::unique_ptr<Context> Context::create_headless() {
    const char* forced = std::getenv("DEPICT_EGL_PLATFORM");
    std::string want = forced ? forced : "";
    std::vector<std::string> order =
        want.empty() ? std::vector<std::string>{"device-hw", "surfaceless", "device", "default"}
                     : std::vector<std::string>{want == "device" ? "device" : want};
    std::string tried;
    for (const auto& name : order) {
        EGLDisplay dpy = EGL_NO_DISPLAY;
        if (name == "device-hw")
            dpy = device_display(true);
        else if (name == "device")
            dpy = device_display(false);
        else if (name == "surfaceless")
            dpy = surfaceless_display();
        else if (name == "default")
            dpy = eglGetDisplay(EGL_DEFAULT_DISPLAY);
        else
            throw GlError("DEPICT_EGL_PLATFORM=" + name +
                          ": valid values are device, surfaceless, default");
        if (dpy == EGL_NO_DISPLAY) {
            tried += " " + name + " (no display)";
            continue;
        }
        EGLint major = 0, minor = 0;
        if (!eglInitialize(dpy, &major, &minor)) {
            tried += " " + name + " (" + egl_error_name(eglGetError()) + ")";
            continue;
        }
        if (!eglBindAPI(EGL_OPENGL_API)) {
            tried += " " + name + " (no desktop OpenGL)";
            eglTerminate(dpy);
            continue;
        }
        const EGLint config_attribs[] = {EGL_SURFACE_TYPE,
                                         EGL_PBUFFER_BIT,
                                         EGL_RENDERABLE_TYPE,
                                         EGL_OPENGL_BIT,
                                         EGL_RED_SIZE,
                                         8,
                                         EGL_GREEN_SIZE,
                                         8,
                                         EGL_BLUE_SIZE,
                                         8,
                                         EGL_NONE};
        EGLConfig config = nullptr;
        EGLint count = 0;
        bool have_config = eglChooseConfig(dpy, config_attribs, &config, 1, &count) && count > 0;
        const bool no_config = epoxy_has_egl_extension(dpy, "EGL_KHR_no_config_context");
        if (!have_config && !no_config) {
            tried += " " + name + " (no OpenGL config)";
            eglTerminate(dpy);
            continue;
        }
        const EGLint ctx_attribs[] = {EGL_CONTEXT_MAJOR_VERSION,
                                      4,
                                      EGL_CONTEXT_MINOR_VERSION,
                                      5,
                                      EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                      EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                      EGL_NONE};
        EGLContext ctx = eglCreateContext(dpy, have_config ? config : EGL_NO_CONFIG_KHR,
                                          EGL_NO_CONTEXT, ctx_attribs);
        if (ctx == EGL_NO_CONTEXT) {
            tried +=
                " " + name + " (no OpenGL 4.5 core context: " + egl_error_name(eglGetError()) + ")";
            eglTerminate(dpy);
            continue;
        }
        EGLSurface surface = EGL_NO_SURFACE;
        if (!epoxy_has_egl_extension(dpy, "EGL_KHR_surfaceless_context") && have_config) {
            const EGLint pb[] = {EGL_WIDTH, 1, EGL_HEIGHT, 1, EGL_NONE};
            surface = eglCreatePbufferSurface(dpy, config, pb);
        }
        if (!eglMakeCurrent(dpy, surface, surface, ctx)) {
            tried += " " + name + " (make current: " + egl_error_name(eglGetError()) + ")";
            eglDestroyContext(dpy, ctx);
            eglTerminate(dpy);
            continue;
        }
        std::unique_ptr<Context> c(new Context());
        c->display_ = dpy;
        c->context_ = ctx;
        c->surface_ = surface;
        c->platform_ = "egl-" + name;
        if (epoxy_gl_version() < 45)
            throw GlError("OpenGL 4.5 is required, the driver gives " +
                          std::to_string(epoxy_gl_version() / 10) + "." +
                          std::to_string(epoxy_gl_version() % 10) + " (" + c->renderer() + ")");
        if (log::level() >= log::Level::Verbose && epoxy_has_gl_extension("GL_KHR_debug")) {
            glEnable(GL_DEBUG_OUTPUT);
            glDebugMessageCallback(debug_callback, nullptr);
        }
        log::verbose("gl: {} on {} ({})", c->version(), c->renderer(), c->platform_);
        return c;
    }
    throw GlError("could not create a headless OpenGL 4.5 context through EGL; tried:" + tried +
                  ". Install libegl-mesa0 and libgl1-mesa-dri (scripts/install-deps.sh).");
}

std::unique_ptr<Context> Context::create_window(int width, int height, const std::string& title) {
#ifdef DEPICT_HAVE_GLFW
    static std::once_flag once;
    static bool ok = false;
    std::call_once(once, [] { ok = glfwInit() == GLFW_TRUE; });
    if (!ok) throw GlError("GLFW could not initialise (no display?)");
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_SRGB_CAPABLE, GLFW_TRUE);
    GLFWwindow* w = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
    if (!w) throw GlError("GLFW could not open an OpenGL 4.5 core window");
    glfwMakeContextCurrent(w);
    std::unique_ptr<Context> c(new Context());
    c->window_ = w;
    c->platform_ = "glfw";
    return c;
#else
    (void)width, (void)height, (void)title;
    throw GlError("depict was built without GLFW: no windowed contexts");
#endif
}

Context::~Context() {
#ifdef DEPICT_HAVE_GLFW
    if (window_) glfwDestroyWindow(window_);
#endif
    if (display_) {
        auto dpy = static_cast<EGLDisplay>(display_);
        eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        if (surface_) eglDestroySurface(dpy, static_cast<EGLSurface>(surface_));
        eglDestroyContext(dpy, static_cast<EGLContext>(context_));
        eglTerminate(dpy);
    }
}

void Context::make_current() {
#ifdef DEPICT_HAVE_GLFW
    if (window_) {
        glfwMakeContextCurrent(window_);
        return;
    }
#endif
    auto s = static_cast<EGLSurface>(surface_ ? surface_ : EGL_NO_SURFACE);
    if (!eglMakeCurrent(static_cast<EGLDisplay>(display_), s, s, static_cast<EGLContext>(context_)))
        throw GlError("eglMakeCurrent failed: " + egl_error_name(eglGetError()));
}

std::string Context::renderer() const {
    const auto* r = glGetString(GL_RENDERER);
    return r ? reinterpret_cast<const char*>(r) : "unknown";
}
std::string Context::version() const {
    const auto* v = glGetString(GL_VERSION);
    return v ? reinterpret_cast<const char*>(v) : "unknown";
}

Context& headless_context() {
    static std::unique_ptr<Context> ctx;
    static std::mutex m;
    std::lock_guard lock(m);
    if (!ctx)
        ctx = Context::create_headless();
    else
        ctx->make_current();
    return *ctx;
}

void check_error(const char* what) {
    GLenum e = glGetError();
    if (e == GL_NO_ERROR) return;
    std::string name;
    switch (e) {
        case GL_INVALID_ENUM:
            name = "GL_INVALID_ENUM";
            break;
        case GL_INVALID_VALUE:
            name = "GL_INVALID_VALUE";
            break;
        case GL_INVALID_OPERATION:
            name = "GL_INVALID_OPERATION";
            break;
        case GL_INVALID_FRAMEBUFFER_OPERATION:
            name = "GL_INVALID_FRAMEBUFFER_OPERATION";
            break;
        case GL_OUT_OF_MEMORY:
            name = "GL_OUT_OF_MEMORY";
            break;
        default:
            name = "GL error " + std::to_string(e);
    }
    while (glGetError() != GL_NO_ERROR) {
    }
    throw GlError(std::string(what) + ": " + name);
}

}  // namespace depict::gl
