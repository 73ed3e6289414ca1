#include "depict/render/toon/toon_renderer.h"

#include <epoxy/gl.h>

#include <algorithm>
#include <string>

#include "depict/color/spaces.h"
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

scene::Style shading_style_at(const scene::StyleReader& r, const char* key) {
    const std::string name = r.string(
        key, r.spec(key).def.is_string() ? r.spec(key).def.get<std::string>() : std::string());
    const auto names = scene::builtin_style_names();
    const bool preset = std::find(names.begin(), names.end(), name) != names.end();
    scene::Style st;
    try {
        st = scene::load_style(preset ? name : r.resolve(name).string());
    } catch (const InputError& e) {
        r.fail(r.path_of(key), e.what());
    }
    const std::string& s = st.shading;
    if (s != "toon" && s != "lambert" && s != "phong" && s != "xtoon")
        r.fail(r.path_of(key),
               "the colour must come from a toon, lambert, phong or xtoon style, not " + s);
    return st;
}

ToonShading toon_shading_from_style(const scene::Style& style) {
    ToonShading s;
    s.mode = style.shading == "lambert" ? ToonShading::Mode::Lambert
             : style.shading == "phong" ? ToonShading::Mode::Phong
                                        : ToonShading::Mode::Toon;
    scene::StyleReader root = style.reader();
    if (s.mode != ToonShading::Mode::Phong && root.has("phong"))
        root.fail("phong", "only the phong renderer takes this");

    const bool phong = s.mode == ToonShading::Mode::Phong;
    scene::StyleReader lam = root.child(phong ? "phong" : "lambert");
    lam.only_schema_keys();
    s.base_color = lam.color("color");
    s.ambient = static_cast<float>(lam.number("ambient"));
    if (phong) {
        s.specular = static_cast<float>(lam.number("specular"));
        s.shininess = static_cast<float>(lam.number("shininess"));
    }

    scene::StyleReader toon = root.child("toon");
    toon.only_schema_keys();
    if (toon.has("texture")) {
        if (toon.has("ramp"))
            toon.fail(toon.path_of("texture"), "give either a texture or a ramp, not both");
        std::string file = toon.string("texture", "");
        image::Image img;
        try {
            img = image::read_image(toon.resolve(file));
        } catch (const InputError& e) {
            toon.fail(toon.path_of("texture"), e.what());
        }
        s.ramp = ramp_from_image(img);
    } else if (toon.has("ramp")) {
        s.ramp = ramp_from_style(toon);
    } else {
        if (toon.has("thresholds")) toon.fail(toon.path_of("thresholds"), "needs a ramp");
        if (toon.has("smooth")) toon.fail(toon.path_of("smooth"), "needs a ramp");
        s.ramp = ToonShading::default_ramp();
    }
    return s;
}

ToonRenderer::ToonRenderer() {
    program_for(ToonShading::Mode::Toon, scene::ColorSource::Style, false);
}

gl::Program& ToonRenderer::program_for(ToonShading::Mode mode, scene::ColorSource color,
                                       bool spots) {
    // TOON_SHADING in toon.frag: 0 Lambert, 1 toon, 2 Phong — the Mode's own numbers;
    // MATERIAL_COLOR: the ColorSource's; LIGHT_SPOTS: whether a light is a spot.
    const int code = static_cast<int>(mode), colour = static_cast<int>(color);
    const int key = code + 4 * colour + 16 * (spots ? 1 : 0);
    auto it = programs_.find(key);
    if (it == programs_.end())
        it = programs_
                 .emplace(key,
                          gl::Program({"mesh.vert", "toon.frag"}, gl::embedded_shader_sources(),
                                      "#define TOON_SHADING " + std::to_string(code) +
                                          "\n#define MATERIAL_COLOR " + std::to_string(colour) +
                                          "\n#define LIGHT_SPOTS " + (spots ? "1" : "0") + "\n"))
                 .first;
    return it->second;
}

void bind_materials(gl::Program& program, const gl::MeshBuffer& mesh, float style_peak) {
    program.set("u_material_count", mesh.bind_materials());
    program.set("u_material_textures", static_cast<int>(gl::MeshBuffer::kMaterialTextureUnit));
    program.set("u_style_peak", style_peak);
}

float luminance_peak(const image::Image& img) {
    float peak = 0.0f;
    for (const auto& p : img.pixels()) peak = std::max(peak, color::luminance(p.r, p.g, p.b));
    return peak;
}

image::Image ToonRenderer::render(const gl::MeshBuffer& mesh, const scene::Camera& cam,
                                  const scene::Style& style, const ToonShading& shading, int width,
                                  int height) {
    draw(mesh, cam, style, shading, width, height);
    return frame_.resolved().read(0);
}

void ToonRenderer::draw(const gl::MeshBuffer& mesh, const scene::Camera& cam,
                        const scene::Style& style, const ToonShading& shading, int width,
                        int height) {
    frame_.begin(width, height, style.samples, style.background);
    const float aspect = static_cast<float>(width) / static_cast<float>(height);
    bool spots = false;
    for (const auto& l : style.lights) spots = spots || l.type == scene::Light::Type::Spot;
    gl::Program& program = program_for(shading.mode, style.color, spots);
    program.use();
    set_view_and_lights(program, cam, style, aspect);
    poses_.bind(program);
    program.set("u_base_color", shading.base_color);
    program.set("u_ambient", shading.ambient);
    program.set("u_specular", shading.specular);
    program.set("u_shininess", shading.shininess);
    const image::Image& ramp = shading.ramp.empty() ? ToonShading::default_ramp() : shading.ramp;
    gl::upload_image(ramp_, ramp);
    ramp_->bind(0);
    program.set("u_ramp", 0);
    if (style.color != scene::ColorSource::Style)
        bind_materials(program, mesh, luminance_peak(ramp));  // a ramp has at most 256 texels

    mesh.draw();
    gl::check_error("drawing with the toon shader");
    frame_.end();
}

}  // namespace depict::render
