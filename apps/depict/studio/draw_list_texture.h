#pragma once
//! \file A Dear ImGui draw list rendered once into a texture (an OpenGL framebuffer) by ImGui's
//! own OpenGL backend, for the window to draw as one quad frame after frame: what a view with
//! thousands of antialiased lines (the canvas's strokes) costs only when it changes. The
//! pixels are the ones drawing the list straight into the window would give.

#include <backends/imgui_impl_opengl3.h>
#include <epoxy/gl.h>
#include <imgui.h>

#include <cstdint>

namespace depict::studio {

class DrawListTexture {
  public:
    DrawListTexture() = default;
    DrawListTexture(const DrawListTexture&) = delete;
    DrawListTexture& operator=(const DrawListTexture&) = delete;
    ~DrawListTexture() { release(); }
    //! \brief Free the GL objects (while the context is current; before it goes).
    void release() {
        if (fbo_) glDeleteFramebuffers(1, &fbo_);
        if (tex_) glDeleteTextures(1, &tex_);
        fbo_ = tex_ = 0;
        w_ = h_ = 0;
    }
    //! \brief Render `list` (window coordinates) into the w × h texture that stands for the
    //! window's pixels from `origin`, over an opaque `clear` colour.
    void render(ImDrawList& list, ImVec2 origin, int w, int h, const ImVec4& clear) {
        if (!tex_ || w != w_ || h != h_) {
            release();
            glCreateTextures(GL_TEXTURE_2D, 1, &tex_);
            glTextureStorage2D(tex_, 1, GL_RGBA8, w, h);
            glTextureParameteri(tex_, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
            glTextureParameteri(tex_, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
            glCreateFramebuffers(1, &fbo_);
            glNamedFramebufferTexture(fbo_, GL_COLOR_ATTACHMENT0, tex_, 0);
            w_ = w, h_ = h;
        }
        GLint before = 0, viewport[4];
        glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &before);
        glGetIntegerv(GL_VIEWPORT, viewport);
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo_);
        glViewport(0, 0, w, h);
        glClearColor(clear.x, clear.y, clear.z, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        ImDrawList* lists[] = {&list};
        ImDrawData data;
        data.Valid = true;
        data.CmdLists = lists;
        data.CmdListsCount = 1;
        data.TotalIdxCount = list.IdxBuffer.Size;
        data.TotalVtxCount = list.VtxBuffer.Size;
        data.DisplayPos = origin;
        data.DisplaySize = ImVec2(static_cast<float>(w), static_cast<float>(h));
        data.FramebufferScale = ImVec2(1.0f, 1.0f);
        ImGui_ImplOpenGL3_RenderDrawData(&data);
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(before));
        glViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
    }
    //! \brief For ImGui's AddImage: the texture's rows run bottom up (OpenGL), so draw it with
    //! uv (0, 1) at the top left and (1, 0) at the bottom right.
    void* im_id() const { return reinterpret_cast<void*>(static_cast<std::intptr_t>(tex_)); }
    int width() const { return w_; }
    int height() const { return h_; }

  private:
    GLuint tex_ = 0, fbo_ = 0;
    int w_ = 0, h_ = 0;
};

}  // namespace depict::studio
