#pragma once
//! \file OpenGL 4.5 core contexts: headless through EGL (Mesa llvmpipe on machines without a
//! GPU, the vendor driver where there is one) and windowed through GLFW (the viewer).

#include <memory>
#include <string>

struct GLFWwindow;

namespace depict::gl {

class Context {
  public:
    //! \brief A headless context with no default framebuffer (render into Framebuffer objects).
    //! Platforms tried in order: a hardware EGL device, Mesa's surfaceless platform, any EGL
    //! device, the default display. DEPICT_EGL_PLATFORM=device|surfaceless|default forces one.
    //! \throw GlError explaining what was tried.
    static std::unique_ptr<Context> create_headless();
    //! \brief A window with a current context (GLFW). \throw GlError without a display.
    static std::unique_ptr<Context> create_window(int width, int height, const std::string& title);

    ~Context();
    Context(const Context&) = delete;
    Context& operator=(const Context&) = delete;

    void make_current();
    GLFWwindow* window() const { return window_; }
    //! \brief GL_RENDERER, GL_VERSION and the EGL platform used, for reports.
    std::string renderer() const;
    std::string version() const;
    const std::string& platform() const { return platform_; }

  private:
    Context() = default;
    void* display_ = nullptr;  // EGLDisplay
    void* context_ = nullptr;  // EGLContext
    void* surface_ = nullptr;  // EGLSurface (pbuffer fallback)
    GLFWwindow* window_ = nullptr;
    std::string platform_;
};

//! \brief One headless context per process, created on first use and made current on the
//! calling thread (renderers and the CLI share it).
Context& headless_context();

//! \brief Throw GlError if glGetError reports an error; `what` names the operation.
void check_error(const char* what);

}  // namespace depict::gl
