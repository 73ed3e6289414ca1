// depict toon-texture SPEC.json|NAME -o TEX.png: build a 2D toon texture for X-Toon from a 1D
// ramp and operators down the detail axis (render/toon/toon_texture.h).
#include <filesystem>
#include <memory>

#include "cli.h"
#include "depict/core/error.h"
#include "depict/core/file.h"
#include "depict/core/log.h"
#include "depict/image/filter.h"
#include "depict/image/io.h"
#include "depict/render/toon/toon_texture.h"

namespace depict::cli {
namespace {

struct TextureOptions {
    std::string spec, output, scale = "";
};

int run_toon_texture(const TextureOptions& o, const Common& common) {
    std::filesystem::path out(o.output);
    if (out.extension() != ".png") throw InputError(o.output, 0, "output must be a .png file");
    const auto& builtin = render::builtin_toon_texture_specs();
    auto it = builtin.find(o.spec + ".json");
    image::Image tex = it != builtin.end() && !std::filesystem::exists(o.spec)
                           ? render::build_toon_texture_file(it->second, "data/toon/" + it->first)
                           : render::build_toon_texture_file(read_file(o.spec, 1 << 24), o.spec);
    if (!o.scale.empty()) {
        auto [w, h] = parse_size(o.scale, "--resize");
        tex = image::resize(tex, w, h, image::ResampleFilter::Triangle);
    }
    image::write_png(out, tex);
    if (common.json)
        print_json({{"verb", "toon-texture"},
                    {"spec", o.spec},
                    {"output", o.output},
                    {"size", {tex.width(), tex.height()}}});
    else
        log::info("wrote {} ({}x{}: tone across, detail down, row 0 = full detail)", o.output,
                  tex.width(), tex.height());
    return 0;
}

}  // namespace

Verb add_toon_texture(CLI::App& app, Common& common) {
    auto o = std::make_shared<TextureOptions>();
    std::string names;
    for (const auto& [f, t] : render::builtin_toon_texture_specs())
        names += (names.empty() ? "" : ", ") + f.substr(0, f.size() - 5);
    CLI::App* sub = app.add_subcommand(
        "toon-texture",
        "Build a 2D X-Toon texture (x: tone, y: detail, top row D = 1) from a spec JSON or a "
        "built-in spec (" +
            names + ")");
    sub->add_option("spec", o->spec, "Texture spec JSON, or a built-in name")->required();
    sub->add_option("-o,--output", o->output, "Output PNG")->required();
    sub->add_option("--resize", o->scale, "Resample the result to WIDTHxHEIGHT");
    add_common(*sub, common);
    return {sub, [o, &common]() { return run_toon_texture(*o, common); }};
}

}  // namespace depict::cli
