#include "canvas_view.h"

#include <fmt/format.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <glm/geometric.hpp>

#include "depict/color/spaces.h"
#include "depict/core/error.h"
#include "depict/core/file.h"
#include "depict/core/log.h"
#include "widgets.h"

namespace depict::studio {

bool is_canvas_command(const std::string& n) {
    static const std::vector<std::string> names = {
        "load", "epsilon",  "option", "lod",  "level",        "stroke",     "undo",
        "redo", "color-by", "view",   "save", "save-drawing", "save-report"};
    return std::find(names.begin(), names.end(), n) != names.end();
}

namespace {

float number(const std::string& s, const Command& c) {
    char* end = nullptr;
    const float x = std::strtof(s.c_str(), &end);
    if (s.empty() || *end != '\0' || !std::isfinite(x))
        throw InputError(c.source, c.line, "'" + s + "' is not a number");
    return x;
}

// A stroke's colour under the view's colouring.
glm::vec4 color_of(const drawing::Stroke& s, const CanvasView& v, int cluster) {
    if (v.color_by == "cluster" && cluster >= 0) return drawing::id_color(cluster);
    if (v.color_by == "category")
        return drawing::id_color(static_cast<int>(std::hash<std::string>{}(s.category) % 97));
    if (v.color_by == "nature") return drawing::id_color(static_cast<int>(s.nature) * 7);
    return s.samples.empty() ? glm::vec4(0, 0, 0, 1) : s.samples.front().color;
}

}  // namespace

void execute_canvas(Canvas& cv, CanvasView& view, const Command& c) {
    const std::string& n = c.name;
    auto warn_if = [&](bool ok) {
        if (!ok) log::warn("{}: {}", c.where(), cv.error());
    };
    if (n == "load") {
        cv.replace(Canvas::read(c.args.at(0)), c.args.at(0));
    } else if (n == "epsilon") {
        warn_if(c.args.at(0) == "auto" ? cv.set_epsilon_auto()
                                       : cv.set_epsilon(number(c.args.at(0), c)));
    } else if (n == "option") {
        warn_if(cv.set_option(c.args.at(0), c.args.at(1)));
    } else if (n == "lod") {
        std::vector<float> scales;
        if (c.args.at(0) != "off") {
            std::size_t from = 0;
            const std::string& s = c.args[0];
            while (from <= s.size()) {
                const auto comma = std::min(s.find(',', from), s.size());
                scales.push_back(number(s.substr(from, comma - from), c));
                from = comma + 1;
            }
        }
        warn_if(cv.set_lod(scales));
    } else if (n == "level") {
        warn_if(cv.set_level(static_cast<int>(number(c.args.at(0), c))));
    } else if (n == "stroke") {
        warn_if(cv.stroke(parse_points(c), view.pen_width));
    } else if (n == "undo") {
        warn_if(cv.undo());
    } else if (n == "redo") {
        warn_if(cv.redo());
    } else if (n == "color-by") {
        view.color_by = c.args.at(0);
    } else if (n == "view") {
        view.layout = c.args.at(0);
    } else if (n == "save") {
        cv.save(c.args.at(0));
    } else if (n == "save-drawing") {
        cv.save_drawing(c.args.at(0));
    } else if (n == "save-report") {
        if (std::filesystem::path(c.args.at(0)).extension() != ".json")
            throw InputError(c.args[0], 0, "a report is a .json file");
        write_file_atomic(c.args[0], cv.report().dump(2) + "\n");
    }
}

void draw_canvas(Canvas& cv, CanvasView& v, ImDrawList* list, ImVec2 a0, ImVec2 a1,
                 bool mouse_free) {
    const drawing::Drawing& in = cv.drawing();
    const simplify::SimplifyResult& r = cv.shown();
    const bool side = v.layout == "side";
    const float panes = side ? 2.0f : 1.0f;
    const float pane_w = (a1.x - a0.x) / panes, pane_h = a1.y - a0.y;
    const float cw = std::max(in.width, 1.0f), ch = std::max(in.height, 1.0f);
    const float fit = std::min(pane_w / cw, pane_h / ch) * 0.95f;
    const float scale = fit * v.zoom;
    auto to_screen = [&](glm::vec2 p, int pane) {
        return ImVec2(a0.x + static_cast<float>(pane) * pane_w + pane_w * 0.5f +
                          (p.x - cw * 0.5f) * scale + v.pan.x,
                      a0.y + pane_h * 0.5f + (p.y - ch * 0.5f) * scale + v.pan.y);
    };
    auto to_canvas = [&](ImVec2 s, int pane) {
        return glm::vec2(
            (s.x - v.pan.x - a0.x - static_cast<float>(pane) * pane_w - pane_w * 0.5f) / scale +
                cw * 0.5f,
            (s.y - v.pan.y - a0.y - pane_h * 0.5f) / scale + ch * 0.5f);
    };
    // The paper and the strokes are drawn into a picture when what they show changes, and
    // each frame draws that picture: one quad instead of thousands of antialiased lines (on
    // llvmpipe those took 30–65 ms a frame on a 400-stroke sketch, cores that the
    // simplification running meanwhile needs).
    const int pw = std::max(1, static_cast<int>(a1.x - a0.x)),
              ph = std::max(1, static_cast<int>(a1.y - a0.y));
    const CanvasView::Drawn key{
        cv.drawing_revision, cv.shown_revision, v.layout, v.color_by, v.zoom, v.pan, pw, ph};
    if (!(key == v.drawn)) {
        ImDrawList pic(ImGui::GetDrawListSharedData());
        pic._ResetForNewFrame();
        pic.PushTextureID(ImGui::GetIO().Fonts->TexID);
        pic.PushClipRect(a0, a1);
        auto paper = [&](int pane) {
            pic.AddRectFilled(to_screen({0, 0}, pane), to_screen({cw, ch}, pane),
                              IM_COL32(250, 248, 242, 255));
        };
        std::vector<ImVec2> pts;
        auto stroke = [&](const drawing::Stroke& s, int pane, ImU32 col) {
            pts.clear();
            float width = 0;
            for (const auto& p : s.samples) {
                pts.push_back(to_screen(p.position, pane));
                width += p.width;
            }
            if (pts.size() < 2) return;
            // Whole pixels: ImGui then draws the line with its antialiased-line texture, two
            // triangles a segment instead of six (llvmpipe sets up every triangle on one core).
            width =
                std::max(1.0f, std::round(width / static_cast<float>(s.samples.size()) * scale));
            pic.AddPolyline(pts.data(), static_cast<int>(pts.size()), col,
                            s.closed ? ImDrawFlags_Closed : ImDrawFlags_None, width);
        };
        const bool show_in = v.layout != "result", show_out = v.layout != "input";
        const int out_pane = side ? 1 : 0;
        paper(0);
        if (side) paper(1);
        if (show_in)
            for (std::size_t i = 0; i < in.strokes.size(); ++i) {
                const int cluster = i < r.stroke_cluster.size() ? r.stroke_cluster[i] : -1;
                glm::vec4 col = color_of(in.strokes[i], v, cluster);
                if (v.layout == "overlay") col.a *= 0.3f;
                stroke(in.strokes[i], 0, im_color(col));
            }
        if (show_out)
            for (std::size_t i = 0; i < r.drawing.strokes.size(); ++i)
                stroke(r.drawing.strokes[i], out_pane,
                       im_color(color_of(r.drawing.strokes[i], v, static_cast<int>(i))));
        v.picture.render(pic, a0, pw, ph, kWindowBackground);
        v.drawn = key;
    }
    list->AddImage(v.picture.im_id(), a0,
                   ImVec2(a0.x + static_cast<float>(pw), a0.y + static_cast<float>(ph)),
                   ImVec2(0, 1), ImVec2(1, 0));

    // The mouse: left drag draws (in the input's pane), right or middle drag pans, wheel zooms.
    const ImGuiIO& io = ImGui::GetIO();
    const bool inside = io.MousePos.x >= a0.x && io.MousePos.x < a1.x && io.MousePos.y >= a0.y &&
                        io.MousePos.y < a1.y;
    if (mouse_free && inside) {
        if (ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
            const glm::vec2 p = to_canvas(io.MousePos, 0);
            if (v.pen.empty() || glm::distance(v.pen.back(), p) > 1.0f / scale) v.pen.push_back(p);
        }
        if (ImGui::IsMouseDragging(ImGuiMouseButton_Right, 0.0f) ||
            ImGui::IsMouseDragging(ImGuiMouseButton_Middle, 0.0f))
            v.pan += glm::vec2(io.MouseDelta.x, io.MouseDelta.y);
        if (io.MouseWheel != 0.0f)
            v.zoom = std::clamp(v.zoom * (io.MouseWheel > 0 ? 1.1f : 0.9f), 0.05f, 50.0f);
    }
    if (!ImGui::IsMouseDown(ImGuiMouseButton_Left) && !v.pen.empty()) {
        // Released: the stroke is merged at ε (a click alone draws nothing).
        if (v.pen.size() >= 2 && !cv.stroke(v.pen, v.pen_width)) v.message = cv.error();
        v.pen.clear();
    }
    if (v.pen.size() >= 2) {
        std::vector<ImVec2> pts;
        for (const auto& p : v.pen) pts.push_back(to_screen(p, 0));
        list->AddPolyline(pts.data(), static_cast<int>(pts.size()), IM_COL32(200, 40, 40, 255),
                          ImDrawFlags_None, std::max(1.0f, v.pen_width * scale));
    }
}

void canvas_panel(Canvas& cv, CanvasView& v, bool timings) {
    ImGui::Text("%s: %zu strokes", std::filesystem::path(cv.name()).filename().c_str(),
                cv.drawing().strokes.size());
    float eps = cv.epsilon();
    if (ImGui::SliderFloat("epsilon", &eps, 0.5f, 100.0f, "%.2f", ImGuiSliderFlags_Logarithmic))
        cv.set_epsilon(eps);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("the scale ε: lines closer than ε may merge");
    ImGui::SameLine();
    if (ImGui::Button("auto")) cv.set_epsilon_auto();
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip(
            "ε from the drawing: its size and the spacing of its near-parallel strokes");
    auto combo = [&](const char* label, const char* option, std::vector<std::string> values,
                     const std::string& now) {
        if (ImGui::BeginCombo(label, now.c_str())) {
            for (const auto& x : values)
                if (ImGui::Selectable(x.c_str(), x == now)) cv.set_option(option, x);
            ImGui::EndCombo();
        }
    };
    const auto& o = cv.options();
    combo("strategy", "strategy", {"average", "longest"},
          o.strategy == simplify::Strategy::Longest ? "longest" : "average");
    combo("attribute", "attribute", {"color", "width", "none"},
          o.attribute == simplify::Attribute::Width  ? "width"
          : o.attribute == simplify::Attribute::None ? "none"
                                                     : "color");
    combo("category by", "category-by", {"none", "layer", "color", "nature"},
          o.category_by == simplify::CategoryBy::Layer    ? "layer"
          : o.category_by == simplify::CategoryBy::Color  ? "color"
          : o.category_by == simplify::CategoryBy::Nature ? "nature"
                                                          : "none");
    float turn = o.junction_turn;
    if (ImGui::SliderFloat("junction turn", &turn, 0.0f, 180.0f, "%.0f°"))
        cv.set_option("junction-turn", fmt::format("{}", turn));
    float overlap = o.overlap_turn;
    if (ImGui::SliderFloat("overlap turn", &overlap, 0.0f, 180.0f, "%.0f°"))
        cv.set_option("overlap-turn", fmt::format("{}", overlap));
    float corner = o.corner_angle;
    if (ImGui::SliderFloat("corner angle", &corner, 1.0f, 180.0f, "%.0f°"))
        cv.set_option("corner-angle", fmt::format("{}", corner));
    float crossing = o.crossing_angle;
    if (ImGui::SliderFloat("crossing angle", &crossing, 0.0f, 90.0f, "%.0f°"))
        cv.set_option("crossing-angle", fmt::format("{}", crossing));
    float cover = o.cover_angle;
    if (ImGui::SliderFloat("cover angle", &cover, 0.0f, 90.0f, "%.0f°"))
        cv.set_option("cover-angle", fmt::format("{}", cover));
    float weight = cv.sketch_weight();
    if (ImGui::SliderFloat("sketch weight", &weight, 0.1f, 10.0f, "%.1f"))
        cv.set_option("sketch-weight", fmt::format("{}", weight));
    combo("preview", "preview", {"auto", "on", "off"}, cv.preview());
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip(
            "while ε grows, show the finer result simplified again until the exact one is "
            "ready (auto: when the exact one takes over %.0f ms)",
            Canvas::kPreviewAfterMs);
    // The level-of-detail series: ε, 2ε, 4ε, 8ε; its level as a second slider.
    bool lod = !cv.lod().empty();
    if (ImGui::Checkbox("levels of detail", &lod)) {
        if (lod) {
            const float e = cv.epsilon();
            cv.set_lod({e, 2 * e, 4 * e, 8 * e});
        } else {
            cv.set_lod({});
        }
    }
    if (lod) {
        int level = cv.level();
        if (ImGui::SliderInt("level", &level, 0, static_cast<int>(cv.lod().size()) - 1))
            cv.set_level(level);
    }
    ImGui::SliderFloat("pen width", &v.pen_width, 0.5f, 20.0f, "%.1f");
    if (ImGui::BeginCombo("colour by", v.color_by.c_str())) {
        for (const char* x : {"cluster", "category", "nature", "none"})
            if (ImGui::Selectable(x, v.color_by == x)) v.color_by = x;
        ImGui::EndCombo();
    }
    if (ImGui::BeginCombo("view", v.layout.c_str())) {
        for (const char* x : {"side", "overlay", "input", "result"})
            if (ImGui::Selectable(x, v.layout == x)) v.layout = x;
        ImGui::EndCombo();
    }
    undo_redo(cv);
    const auto& r = cv.shown();
    const char* state = cv.showing_preview() ? ", preview, simplifying..."
                        : cv.busy()          ? ", simplifying..."
                                             : "";
    if (timings)
        ImGui::Text("%zu lines -> %zu (%.1f ms)%s", cv.drawing().strokes.size(),
                    r.drawing.strokes.size(), cv.showing_preview() ? cv.preview_ms : cv.simplify_ms,
                    state);
    else
        ImGui::Text("%zu lines -> %zu%s", cv.drawing().strokes.size(), r.drawing.strokes.size(),
                    state);
    error_line(cv.error());
    save_row(v.save_as, v.message, ".svg or .png: the simplified drawing",
             [&](const std::string& path) { cv.save(path); });
}

}  // namespace depict::studio
