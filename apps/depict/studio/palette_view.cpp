#include "palette_view.h"

#include <fmt/format.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <filesystem>
#include <set>

#include "../cli.h"
#include "depict/color/spaces.h"
#include "depict/color/terms.h"
#include "depict/core/error.h"
#include "depict/core/file.h"
#include "depict/core/log.h"
#include "depict/palette/pictures.h"
#include "widgets.h"

namespace depict::studio {
namespace fs = std::filesystem;

bool is_palette_command(const std::string& n) {
    static const std::vector<std::string> names = {
        "picture",      "palette",           "edit",        "transfer",
        "palette-view", "save-palette",      "save-target", "save-recolored",
        "save-swatch",  "save-segmentation", "save-scatter"};
    return std::find(names.begin(), names.end(), n) != names.end();
}

void execute_palette(PaletteTool& tool, PaletteView& view, const Command& c) {
    const std::string& n = c.name;
    auto warn_if = [&](bool ok) {
        if (!ok) log::warn("{}: {}", c.where(), tool.error());
    };
    auto output = [&](std::initializer_list<const char*> exts, const char* what) {
        cli::check_output(c.args.at(0), exts, what);
        check_not_input(c.args.at(0));
        return c.args.at(0);
    };
    if (n == "palette") {
        warn_if(tool.set_option(c.args.at(0), c.args.at(1)));
    } else if (n == "edit") {
        warn_if(tool.edit(c.args.at(0), c.args.at(1), c.args.at(2)));
    } else if (n == "transfer") {
        warn_if(tool.transfer(c.args.at(0) == "off" ? "" : c.args.at(0)));
    } else if (n == "palette-view") {
        view.layout = c.args.at(0);
    } else if (n == "save-palette") {
        tool.save_palette(output({".json", ".gpl", ".css"}, "save-palette"));
    } else if (n == "save-target") {
        tool.save_target(output({".json"}, "save-target"));
    } else if (n == "save-recolored") {
        tool.save_recolored(output({".png"}, "save-recolored"));
    } else if (n == "save-swatch") {
        tool.save_picture("swatch", output({".png", ".svg"}, "save-swatch"));
    } else if (n == "save-segmentation") {
        tool.save_picture("segmentation", output({".png"}, "save-segmentation"));
    } else if (n == "save-scatter") {
        tool.save_picture("scatter", output({".png"}, "save-scatter"));
    }
}

namespace {

// The pictures a layout shows: one or two of picture, recolored, swatch, segmentation, scatter.
std::vector<std::string> shown_pictures(const std::string& layout) {
    if (layout == "side") return {"picture", "recolored"};
    return {layout};
}

const image::Image* picture_of(PaletteTool& tool, const PaletteTool::Result* r,
                               const std::string& which,
                               std::map<std::string, image::Image>& made) {
    if (which == "picture") return &tool.picture();
    if (!r || !r->extraction) return nullptr;
    if (which == "recolored") return &r->recolored;
    auto it = made.find(which);
    if (it == made.end()) {
        image::Image img = which == "swatch"         ? palette::swatch_image(r->extraction->palette)
                           : which == "segmentation" ? palette::segmentation_image(*r->extraction)
                                                     : palette::scatter_image(*r->extraction);
        it = made.emplace(which, std::move(img)).first;
    }
    return &it->second;
}

ImVec4 im_srgb(const glm::dvec3& srgb) {
    return ImVec4(static_cast<float>(std::clamp(srgb.r, 0.0, 1.0)),
                  static_cast<float>(std::clamp(srgb.g, 0.0, 1.0)),
                  static_cast<float>(std::clamp(srgb.b, 0.0, 1.0)), 1.0f);
}

}  // namespace

void draw_palette(PaletteTool& tool, PaletteView& view, ImDrawList* list, ImVec2 area_min,
                  ImVec2 area_max) {
    const PaletteTool::Result* r = tool.shown();
    // New result (or layout): upload the pictures it shows.
    const auto wanted = shown_pictures(view.layout);
    const int key = r ? r->serial : 0;
    const bool fresh = key != view.uploaded || view.layout != view.uploaded_layout;
    if (fresh) {
        std::map<std::string, image::Image> made;
        for (const auto& w : wanted) {
            // The picture itself never changes (a new one is a new tool): uploaded once.
            if (w == "picture" && view.textures.count(w) && view.textures[w]) continue;
            const image::Image* img = picture_of(tool, r, w, made);
            if (!img || img->empty()) continue;
            auto& tex = view.textures[w];
            if (!tex) tex = std::make_unique<PictureTexture>();
            tex->upload(*img);
        }
        view.uploaded = key;
        view.uploaded_layout = view.layout;
    }
    // Fitted side by side in the area, a small gap between.
    const float gap = 8.0f;
    const float aw = area_max.x - area_min.x, ah = area_max.y - area_min.y;
    const float cell_w =
        (aw - gap * static_cast<float>(wanted.size() + 1)) / static_cast<float>(wanted.size());
    for (std::size_t i = 0; i < wanted.size(); ++i) {
        auto it = view.textures.find(wanted[i]);
        if (it == view.textures.end() || !it->second || it->second->width() == 0) continue;
        const PictureTexture& t = *it->second;
        const float s = std::min(cell_w / static_cast<float>(t.width()),
                                 (ah - 2 * gap) / static_cast<float>(t.height()));
        const float w = static_cast<float>(t.width()) * s, h = static_cast<float>(t.height()) * s;
        const float x0 =
            area_min.x + gap + static_cast<float>(i) * (cell_w + gap) + (cell_w - w) / 2;
        const float y0 = area_min.y + (ah - h) / 2;
        list->AddImage(t.im_id(), ImVec2(x0, y0), ImVec2(x0 + w, y0 + h));
    }
}

void palette_panel(PaletteTool& tool, PaletteView& v, bool timings) {
    ImGui::Text("%s: %d×%d", fs::path(tool.name()).filename().c_str(), tool.picture().width(),
                tool.picture().height());
    const cli::PaletteArgs& a = tool.args();
    // Sliders act when released: each release is one recomputation (and one undo step).
    auto slider = [&](const char* label, const char* option, double now, float lo, float hi,
                      const char* fmt_str) {
        float x = static_cast<float>(now);
        ImGui::SliderFloat(label, &x, lo, hi, fmt_str);
        if (ImGui::IsItemDeactivatedAfterEdit()) tool.set_option(option, fmt::format("{}", x));
    };
    slider("tolerance", "tolerance", a.tolerance, 0.5f, 40.0f, "%.1f");
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("t: modes closer than this (ΔE) make one prototype");
    slider("sigma d", "sigma-d", a.sigma_d, 1.0f, 15.0f, "%.1f px");
    slider("sigma r", "sigma-r", a.sigma_r, 0.5f, 20.0f, "%.1f");
    int maxc = a.max_colors;
    ImGui::SliderInt("max colours", &maxc, 0, 32, maxc == 0 ? "off" : "%d");
    if (ImGui::IsItemDeactivatedAfterEdit()) tool.set_option("max-colors", std::to_string(maxc));
    if (ImGui::BeginCombo("metric", a.metric.c_str())) {
        for (const char* m : {"din99b", "lab", "din99", "din99c", "din99d", "din99o"})
            if (ImGui::Selectable(m, a.metric == m)) tool.set_option("metric", m);
        ImGui::EndCombo();
    }
    bool apart = a.keep_terms_apart;
    if (ImGui::Checkbox("keep colour terms apart", &apart))
        tool.set_option("keep-terms-apart", apart ? "on" : "off");

    const PaletteTool::Result* r = tool.shown();
    if (tool.busy()) {
        const float done = tool.rows_total() ? static_cast<float>(tool.rows_done()) /
                                                   static_cast<float>(tool.rows_total())
                                             : 0.0f;
        ImGui::ProgressBar(done, ImVec2(-1, 0), done < 1.0f ? "mean shift" : "prototypes");
    }
    if (ImGui::BeginCombo("view", v.layout.c_str())) {
        for (const char* x : {"side", "picture", "recolored", "swatch", "segmentation", "scatter"})
            if (ImGui::Selectable(x, v.layout == x)) v.layout = x;
        ImGui::EndCombo();
    }
    if (r && r->extraction) {
        const auto& protos = r->extraction->palette.prototypes;
        const auto& target = r->plan.target.prototypes;
        if (timings)
            ImGui::Text("%zu prototypes (%.0f ms)", protos.size(), r->ms);
        else
            ImGui::Text("%zu prototypes", protos.size());
        // The prototypes: the source colour, and the target beside it once edited.
        for (std::size_t i = 0; i < protos.size() && i < 64; ++i) {
            ImGui::PushID(static_cast<int>(i));
            if (i % 8 != 0) ImGui::SameLine();
            const ImVec4 col = im_srgb(i < target.size() ? target[i].srgb : protos[i].srgb);
            if (ImGui::ColorButton("##p", col, ImGuiColorEditFlags_NoTooltip, ImVec2(24, 24)))
                v.selected = static_cast<int>(i);
            if (ImGui::IsItemHovered())
                ImGui::SetTooltip("%zu: %s %.1f%% %s", i + 1, color::to_hex(protos[i].srgb).c_str(),
                                  100.0 * protos[i].share,
                                  color::term_name(protos[i].term).c_str());
            ImGui::PopID();
        }
        v.selected = std::clamp(v.selected, 0, static_cast<int>(protos.size()) - 1);
        const auto& p = protos[static_cast<std::size_t>(v.selected)];
        ImGui::Text("prototype %d: %s, %s (%.0f%%)", v.selected + 1, color::to_hex(p.srgb).c_str(),
                    color::term_name(p.term).c_str(), 100.0 * p.share);
        const std::string k = std::to_string(v.selected + 1);
        ImGui::SliderFloat("lightness", &v.lightness, -40.0f, 40.0f, "%+.0f");
        if (ImGui::IsItemDeactivatedAfterEdit() && v.lightness != 0)
            tool.edit(k, "lightness", fmt::format("{:+}", v.lightness)), v.lightness = 0;
        ImGui::SliderFloat("chroma", &v.chroma, 0.0f, 3.0f, "×%.2f");
        if (ImGui::IsItemDeactivatedAfterEdit() && v.chroma != 1)
            tool.edit(k, "chroma", fmt::format("{}", v.chroma)), v.chroma = 1;
        ImGui::SliderFloat("hue", &v.hue, -180.0f, 180.0f, "%+.0f°");
        if (ImGui::IsItemDeactivatedAfterEdit() && v.hue != 0)
            tool.edit(k, "hue", fmt::format("{:+}", v.hue)), v.hue = 0;
        ImGui::SliderFloat("spread", &v.spread, 0.1f, 3.0f, "×%.2f");
        if (ImGui::IsItemDeactivatedAfterEdit() && v.spread != 1)
            tool.edit(k, "scale", fmt::format("{}", v.spread)), v.spread = 1;
        // Every prototype a basic colour term names, at once.
        std::set<color::BasicTerm> terms;
        for (const auto& q : protos) terms.insert(q.term);
        ImGui::TextUnformatted("hue +30° for every:");
        for (auto t : terms) {
            ImGui::SameLine();
            const std::string name = color::term_name(t);
            if (ImGui::SmallButton(name.c_str())) tool.edit(name, "hue", "+30");
        }
        if (!tool.edits().empty()) {
            std::string all;
            for (const auto& e : tool.edits()) all += (all.empty() ? "" : " ") + e;
            ImGui::TextWrapped("edits: %s", all.c_str());
        }
    }
    undo_redo(tool);
    ImGui::SetNextItemWidth(180);
    ImGui::InputText("##transfer", &v.transfer_path);
    ImGui::SameLine();
    if (ImGui::Button("transfer from")) tool.transfer(v.transfer_path);
    if (!tool.transfer_source().empty()) {
        ImGui::SameLine();
        if (ImGui::Button("off")) tool.transfer("");
    }
    error_line(tool.error());
    save_row(v.save_as, v.message, ".json, .gpl, .css: the palette; .png: the recoloured picture",
             [&](const std::string& path) {
                 if (fs::path(path).extension() == ".png")
                     tool.save_recolored(path);
                 else
                     tool.save_palette(path);
             });
}

}  // namespace depict::studio
