#include "depict/render/toon/toon_renderer.h"

#include <epoxy/gl.h>
#include <glm/gtc/matrix_inverse.hpp>

#include "depict/core/error.h"
#include "depict/gl/context.h"
#include "depict/gl/shader_source.h"
#include "depict/image/io.h"
#include "depict/render/toon/toon_ramp.h"

namespace depict::render {

const image::Image& ToonShading::default_ramp() {
    // The ramp of the built-in `toon` preset (data/styles/toon.json).
    static const image::Image ramp = toon_shading_from_style(scene::load_style("toon")).ramp;
    return ramp;
}

ToonShading toon_shading_from_style(const scene::Style& style) {
    ToonShading s;
    s.mode = style.shading == "lambert" ? ToonShading::Mode::Lambert : ToonShading::Mode::Toon;
    scene::StyleReader root = style.reader();

    scene::StyleReader lam = root.child("lambert");
    lam.only_keys({"color", "ambient"});
    s.base_color = lam.color("color", lam.color_at(nlohmann::json("#cbbba0"), "lambert.color"));
    s.ambient = static_cast<float>(lam.number("ambient", 0.1, 0.0, 1.0));

    scene::StyleReader toon = root.child("toon");
    toon.only_keys({"ramp", "thresholds", "smooth", "texture"});
    if (toon.has("texture")) {
        if (toon.has("ramp")) toon.fail(toon.path_of("texture"), "give either a texture or a ramp, not both");
        std::string file = toon.string("texture", "");
        image::Image img;
        try {
            img = image::read_image(toon.resolve(file));
        } catch (const InputError& e) {
            toon.fail(toon.path_of("texture"), e.what());
        }
        s.ramp = ramp_from_image(img);
    } else if (toon.has("ramp")) {
        const auto& ramp = toon.array("ramp");
        if (ramp.empty() || ramp.size() > 64) toon.fail(toon.path_of("ramp"), "needs 1 to 64 colours");
        std::vector<glm::vec4> colors;
        for (std::size_t i = 0; i < ramp.size(); ++i)
            colors.push_back(toon.color_at(ramp[i], toon.path_of("ramp") + "[" + std::to_string(i) + "]"));
        std::vector<float> thresholds = equal_thresholds(static_cast<int>(colors.size()));
        if (toon.has("thresholds")) {
            const auto& t = toon.array("thresholds");
            thresholds.clear();
            for (std::size_t i = 0; i < t.size(); ++i) {
                std::string p = toon.path_of("thresholds") + "[" + std::to_string(i) + "]";
                if (!t[i].is_number() || !(t[i].get<double>() > 0.0 && t[i].get<double>() < 1.0))
                    toon.fail(p, "must be a number in (0, 1)");
                if (i > 0 && !(t[i].get<double>() > t[i - 1].get<double>()))
                    toon.fail(p, "thresholds must increase");
                thresholds.push_back(t[i].get<float>());
            }
            if (thresholds.size() + 1 != colors.size())
                toon.fail(toon.path_of("thresholds"),
                          "needs " + std::to_string(colors.size() - 1) + " values for " +
                              std::to_string(colors.size()) + " colours, got " +
                              std::to_string(thresholds.size()));
        }
        float smooth = static_cast<float>(toon.number("smooth", 0.0, 0.0, 1.0));
        s.ramp = make_banded_ramp(colors, thresholds, smooth);
    } else {
        if (toon.has("thresholds")) toon.fail(toon.path_of("thresholds"), "needs a ramp");
        if (toon.has("smooth")) toon.fail(toon.path_of("smooth"), "needs a ramp");
        s.ramp = ToonShading::default_ramp();
    }
    return s;
}

ToonRenderer::ToonRenderer()
    : toon_program_({"mesh.vert", "toon.frag"}, gl::embedded_shader_sources(), "#define TOON_SHADING 1\n"),
      lambert_program_({"mesh.vert", "toon.frag"}, gl::embedded_shader_sources(), "#define TOON_SHADING 0\n") {}

void ToonRenderer::ensure_targets(int width, int height, int samples) {
    if (resolved_ && resolved_->width() == width && resolved_->height() == height &&
        samples_ == samples)
        return;
    samples_ = samples;
    msaa_.reset();
    // Half floats: linear light with 10 mantissa bits is finer than any 8-bit sRGB step, and
    // halves the memory traffic of the multisampled target.
    resolved_ = std::make_unique<gl::Framebuffer>(width, height, std::vector<unsigned>{GL_RGBA16F});
    if (samples > 1)
        msaa_ = std::make_unique<gl::Framebuffer>(width, height, std::vector<unsigned>{GL_RGBA16F},
                                                  true, samples);
}

image::Image ToonRenderer::render(const gl::MeshBuffer& mesh, const scene::Camera& cam,
                                  const scene::Style& style, const ToonShading& shading,
                                  int width, int height) {
    draw(mesh, cam, style, shading, width, height);
    return resolved_->read(0);
}

void ToonRenderer::draw(const gl::MeshBuffer& mesh, const scene::Camera& cam,
                        const scene::Style& style, const ToonShading& shading, int width,
                        int height) {
    ensure_targets(width, height, style.samples);
    gl::Framebuffer& target = msaa_ ? *msaa_ : *resolved_;
    target.bind();
    target.clear(0, style.background);
    target.clear_depth();
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDisable(GL_CULL_FACE);
    if (msaa_) glEnable(GL_MULTISAMPLE);

    const float aspect = static_cast<float>(width) / static_cast<float>(height);
    const glm::mat4 view = cam.view();
    gl::Program& program_ = shading.mode == ToonShading::Mode::Toon ? toon_program_ : lambert_program_;
    program_.use();
    program_.set("u_model_view", view);
    program_.set("u_normal_matrix", glm::mat3(glm::inverseTranspose(view)));
    program_.set("u_projection", cam.projection(aspect));
    const int count = static_cast<int>(std::min<std::size_t>(style.lights.size(), 8));
    std::vector<glm::vec4> lights, colors;
    for (int i = 0; i < count; ++i) {
        const auto& l = style.lights[static_cast<std::size_t>(i)];
        lights.push_back(scene::view_space(l, cam));
        colors.emplace_back(l.color * l.intensity, 1.0f);
    }
    program_.set("u_light_count", count);
    program_.set_array("u_light", lights);
    program_.set_array("u_light_color", colors);
    program_.set("u_base_color", shading.base_color);
    program_.set("u_ambient", shading.ambient);
    const image::Image& ramp = shading.ramp.empty() ? ToonShading::default_ramp() : shading.ramp;
    if (!ramp_ || ramp_->width() != ramp.width() || ramp_->height() != ramp.height())
        ramp_ = std::make_unique<gl::Texture2D>(ramp);
    else
        glTextureSubImage2D(ramp_->id(), 0, 0, 0, ramp.width(), ramp.height(), GL_RGBA, GL_FLOAT, ramp.data());
    ramp_->bind(0);
    program_.set("u_ramp", 0);

    mesh.draw();
    gl::check_error("drawing with the toon shader");
    if (msaa_) msaa_->resolve(*resolved_);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

}  // namespace depict::render
