#include "pattern_view.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <glm/geometric.hpp>

#include "canvas.h"
#include "depict/color/spaces.h"
#include "depict/core/error.h"
#include "depict/core/file.h"
#include "depict/core/log.h"
#include "widgets.h"

namespace depict::studio {

bool is_pattern_command(const std::string& n) {
    static const std::vector<std::string> names = {
        "reference",     "ref-stroke",   "pattern",      "region",        "path",
        "rect",          "clear-target", "save-pattern", "save-analysis", "save-pattern-report",
        "save-reference"};
    return std::find(names.begin(), names.end(), n) != names.end();
}

void execute_pattern(PatternTool& tool, PatternView& view, const Command& c) {
    const std::string& n = c.name;
    auto warn_if = [&](bool ok) {
        if (!ok) log::warn("{}: {}", c.where(), tool.error());
    };
    auto output = [&]() {
        check_not_input(c.args.at(0));
        return c.args.at(0);
    };
    if (n == "reference") {
        tool.set_reference(Canvas::read(c.args.at(0)), c.args.at(0));
    } else if (n == "ref-stroke") {
        warn_if(tool.reference_stroke(parse_points(c), view.pen_width));
    } else if (n == "pattern") {
        warn_if(tool.set_option(c.args.at(0), c.args.at(1)));
    } else if (n == "region") {
        warn_if(tool.region(parse_points(c)));
    } else if (n == "path") {
        warn_if(tool.path(parse_points(c)));
    } else if (n == "rect") {
        int w = 0, h = 0;
        char tail = 0;
        if (std::sscanf(c.args.at(0).c_str(), "%dx%d%c", &w, &h, &tail) != 2)
            throw InputError(c.source, c.line, "expected rect WIDTHxHEIGHT");
        warn_if(tool.rect(w, h));
    } else if (n == "clear-target") {
        warn_if(tool.clear_target());
    } else if (n == "save-pattern") {
        tool.save(output());
    } else if (n == "save-analysis") {
        tool.save_analysis(output());
    } else if (n == "save-pattern-report") {
        tool.save_report(output());
    } else if (n == "save-reference") {
        tool.save_reference(output());
    }
}

void draw_pattern(PatternTool& tool, PatternView& v, ImDrawList* list, ImVec2 a0, ImVec2 a1,
                  bool mouse_free) {
    const PatternTool::Result* r = tool.shown();
    const drawing::Drawing& ref = tool.reference();
    const drawing::Drawing target = tool.target_drawing();
    const float pane_w = (a1.x - a0.x) / 2.0f, pane_h = a1.y - a0.y;
    // Each pane fits its canvas: the reference's, and the target's (the pattern's when bigger).
    glm::vec2 size[2] = {{std::max(ref.width, 1.0f), std::max(ref.height, 1.0f)},
                         {std::max(ref.width, 1.0f), std::max(ref.height, 1.0f)}};
    if (r && !r->pattern.strokes.empty())
        size[1] = glm::max(size[1], glm::vec2(r->pattern.width, r->pattern.height));
    float scale[2];
    for (int p = 0; p < 2; ++p) scale[p] = std::min(pane_w / size[p].x, pane_h / size[p].y) * 0.92f;
    auto to_screen = [&](glm::vec2 q, int p) {
        return ImVec2(a0.x + static_cast<float>(p) * pane_w + pane_w * 0.5f +
                          (q.x - size[p].x * 0.5f) * scale[p],
                      a0.y + pane_h * 0.5f + (q.y - size[p].y * 0.5f) * scale[p]);
    };
    auto to_canvas = [&](ImVec2 s, int p) {
        return glm::vec2((s.x - a0.x - static_cast<float>(p) * pane_w - pane_w * 0.5f) / scale[p] +
                             size[p].x * 0.5f,
                         (s.y - a0.y - pane_h * 0.5f) / scale[p] + size[p].y * 0.5f);
    };
    std::vector<ImVec2> pts;
    auto stroke = [&](const drawing::Stroke& s, int p, ImU32 col, float min_w = 1.0f) {
        pts.clear();
        float width = 0;
        for (const auto& q : s.samples) {
            pts.push_back(to_screen(q.position, p));
            width += q.width;
        }
        if (pts.size() < 2) return;
        width = std::max(min_w, width / static_cast<float>(s.samples.size()) * scale[p]);
        list->AddPolyline(pts.data(), static_cast<int>(pts.size()), col,
                          s.closed ? ImDrawFlags_Closed : ImDrawFlags_None, width);
    };
    for (int p = 0; p < 2; ++p)
        list->AddRectFilled(to_screen({0, 0}, p), to_screen(size[p], p),
                            IM_COL32(250, 248, 242, 255));
    // Left: the reference with its elements' boxes (depict analyze's picture).
    if (r && r->analysis)
        for (const auto& s : synth::analysis_drawing(*r->analysis).strokes)
            stroke(s, 0, im_color(s.samples.empty() ? glm::vec4(0, 0, 0, 1) : s.samples[0].color));
    else
        for (const auto& s : ref.strokes) stroke(s, 0, IM_COL32(20, 20, 20, 255));
    // Right: the target's outline, then the pattern.
    for (const auto& s : target.strokes) stroke(s, 1, IM_COL32(120, 150, 200, 255), 1.5f);
    if (r)
        for (const auto& s : r->pattern.strokes)
            stroke(s, 1, im_color(s.samples.empty() ? glm::vec4(0, 0, 0, 1) : s.samples[0].color));

    // The mouse: a left drag draws in the pane it starts in; on release the line is a reference
    // stroke (left) or a region ring (right; with shift, a path).
    const ImGuiIO& io = ImGui::GetIO();
    const bool inside = io.MousePos.x >= a0.x && io.MousePos.x < a1.x && io.MousePos.y >= a0.y &&
                        io.MousePos.y < a1.y;
    if (mouse_free && inside && ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
        if (v.pen.empty()) v.pen_pane = io.MousePos.x < a0.x + pane_w ? 0 : 1;
        const glm::vec2 q = to_canvas(io.MousePos, v.pen_pane);
        if (v.pen.empty() || glm::distance(v.pen.back(), q) > 1.0f / scale[v.pen_pane])
            v.pen.push_back(q);
    }
    if (!ImGui::IsMouseDown(ImGuiMouseButton_Left) && !v.pen.empty()) {
        bool ok = true;
        if (v.pen.size() >= 2) {
            if (v.pen_pane == 0)
                ok = tool.reference_stroke(v.pen, v.pen_width);
            else if (io.KeyShift)
                ok = tool.path(v.pen);
            else
                ok = tool.region(v.pen);
        }
        if (!ok) v.message = tool.error();
        v.pen.clear();
    }
    if (v.pen.size() >= 2) {
        pts.clear();
        for (const auto& q : v.pen) pts.push_back(to_screen(q, v.pen_pane));
        list->AddPolyline(pts.data(), static_cast<int>(pts.size()), IM_COL32(200, 40, 40, 255),
                          ImDrawFlags_None, 2.0f);
    }
}

void pattern_panel(PatternTool& tool, PatternView& v, bool timings) {
    ImGui::Text("%s: %zu strokes", std::filesystem::path(tool.name()).filename().c_str(),
                tool.reference().strokes.size());
    float scale = static_cast<float>(tool.scale());
    ImGui::SliderFloat("scale", &scale, 0.5f, 100.0f, "%.1f", ImGuiSliderFlags_Logarithmic);
    if (ImGui::IsItemDeactivatedAfterEdit()) tool.set_option("scale", fmt::format("{}", scale));
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("ε of the analysis: strokes closer than ε make one element");
    if (ImGui::BeginCombo("fit", tool.fit().c_str())) {
        for (const char* f : {"skeleton", "outline"})
            if (ImGui::Selectable(f, tool.fit() == f)) tool.set_option("fit", f);
        ImGui::EndCombo();
    }
    int rings = tool.rings();
    ImGui::SliderInt("rings", &rings, 1, 5);
    if (ImGui::IsItemDeactivatedAfterEdit()) tool.set_option("rings", std::to_string(rings));
    float variation = static_cast<float>(tool.variation());
    ImGui::SliderFloat("variation", &variation, 0.0f, 1.0f, "%.2f");
    if (ImGui::IsItemDeactivatedAfterEdit())
        tool.set_option("variation", fmt::format("{}", variation));
    int seed = static_cast<int>(tool.seed());
    if (ImGui::InputInt("seed", &seed) && seed >= 0) tool.set_option("seed", std::to_string(seed));
    bool orient = tool.orient();
    if (ImGui::Checkbox("orient along the path", &orient))
        tool.set_option("orient", orient ? "on" : "off");
    ImGui::SliderFloat("pen width", &v.pen_width, 0.5f, 10.0f, "%.1f");
    ImGui::TextDisabled(
        "drag on the right: a region ring (shift: a path);\n"
        "on the left: a reference stroke");
    if (ImGui::Button("fill the whole canvas"))
        tool.rect(static_cast<int>(std::max(1.0f, tool.reference().width)),
                  static_cast<int>(std::max(1.0f, tool.reference().height)));
    ImGui::SameLine();
    ImGui::BeginDisabled(!tool.has_target());
    if (ImGui::Button("clear target")) tool.clear_target();
    ImGui::EndDisabled();
    undo_redo(tool);
    if (const PatternTool::Result* r = tool.shown(); r && r->analysis) {
        const std::size_t out = r->pattern.strokes.size();
        if (timings)
            ImGui::Text("%zu elements; %zu strokes synthesised (%.0f ms)%s",
                        r->analysis->elements.size(), out, r->ms,
                        tool.busy() ? ", working..." : "");
        else
            ImGui::Text("%zu elements; %zu strokes synthesised%s", r->analysis->elements.size(),
                        out, tool.busy() ? ", working..." : "");
    }
    error_line(tool.error());
    save_row(v.save_as, v.message, ".svg or .png: the synthesised pattern",
             [&](const std::string& path) { tool.save(path); });
}

}  // namespace depict::studio
