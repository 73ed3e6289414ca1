#include "panel.h"

#include <fmt/format.h>
#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "depict/color/spaces.h"
#include "depict/core/error.h"
#include "depict/render/toon/toon_texture.h"
#include "depict/scene/style_schema.h"

namespace depict::studio {
namespace fs = std::filesystem;
using nlohmann::json;
using scene::ParamSpec;
using scene::ParamType;

std::string hex_of(const float c[4]) {
    auto byte = [](float v) {
        return static_cast<int>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
    };
    return c[3] >= 1.0f ? fmt::format("#{:02x}{:02x}{:02x}", byte(c[0]), byte(c[1]), byte(c[2]))
                        : fmt::format("#{:02x}{:02x}{:02x}{:02x}", byte(c[0]), byte(c[1]),
                                      byte(c[2]), byte(c[3]));
}

namespace {

std::string join(const std::string& prefix, const std::string& key) {
    return prefix.empty() ? key : prefix + "." + key;
}

void tooltip(const ParamSpec& s) {
    if (!ImGui::IsItemHovered()) return;
    const std::string range = scene::describe_range(s);
    ImGui::SetTooltip("%s\n%s%s%s", s.path.c_str(), s.doc.c_str(), range.empty() ? "" : "\n",
                      range.c_str());
}

// The colour a document value stands for, in sRGB 0–1 (what the widget edits).
void srgb_of(const Session& session, const json* v, const json& def, float out[4]) {
    out[0] = out[1] = out[2] = 0.5f;
    out[3] = 1.0f;
    const json& value = v ? *v : def;
    if (value.is_null()) return;
    try {
        const glm::vec4 lin = session.style().reader().color_at(value, "colour");
        const glm::dvec3 s = color::linear_to_srgb(glm::dvec3(lin));
        out[0] = static_cast<float>(s.r);
        out[1] = static_cast<float>(s.g);
        out[2] = static_cast<float>(s.b);
        out[3] = lin.a;
    } catch (const InputError&) {
    }
}

std::vector<std::string> builtins_of(const ParamSpec& s) {
    std::vector<std::string> out;
    for (const auto& c : s.choices) {
        if (c == "<styles>") {
            for (const auto& n : scene::builtin_style_names()) out.push_back(n);
        } else if (c == "<toon textures>") {
            for (const auto& [f, t] : render::builtin_toon_texture_specs())
                out.push_back(f.substr(0, f.size() - 5));
        } else {
            out.push_back(c);
        }
    }
    return out;
}

// Files a file parameter may name, beside the style (or in the working folder).
std::vector<std::string> files_beside(const Session& session, const ParamSpec& s) {
    std::vector<std::string> out;
    const fs::path folder =
        session.style_file().empty() ? fs::path(".") : fs::path(session.style_file()).parent_path();
    const bool styles = !s.choices.empty() && s.choices[0] == "<styles>";
    std::error_code ec;
    for (fs::directory_iterator it(folder.empty() ? "." : folder, ec), end; !ec && it != end;
         it.increment(ec)) {
        const std::string ext = it->path().extension().string();
        if (!it->is_regular_file(ec)) continue;
        if (ext == ".png" || ext == ".PNG" ||
            ((styles || s.like == "toon_texture") && ext == ".json"))
            out.push_back(it->path().filename().string());
        if (out.size() > 200) break;
    }
    std::sort(out.begin(), out.end());
    return out;
}

void field(Session& session, const ParamSpec& s, const json* v, const std::string& path) {
    ImGui::PushID(path.c_str());
    const std::string label = s.key();
    const char* name = label.c_str();
    switch (s.type) {
        case ParamType::Number: {
            const bool off = v && v->is_boolean();
            if (s.or_false) {
                // On (its value, or the default when absent) or false: off.
                bool on = !off;
                if (ImGui::Checkbox("##on", &on))
                    on ? session.unset(path) : session.set(path, false);
                tooltip(s);
                ImGui::SameLine();
                if (!on) {
                    ImGui::TextDisabled("%s: off", name);
                    tooltip(s);
                    break;
                }
            } else if (s.def.is_null()) {
                // Absent: automatic (it depends on the scene); a checkbox sets a value.
                bool on = v != nullptr;
                if (ImGui::Checkbox("##on", &on)) {
                    if (on)
                        session.set(path, s.lo_open ? s.lo + 1 : s.lo);
                    else
                        session.unset(path);
                }
                tooltip(s);
                ImGui::SameLine();
                if (!on) {
                    ImGui::TextDisabled("%s: automatic", name);
                    tooltip(s);
                    break;
                }
            }
            float x = static_cast<float>(v && v->is_number() ? v->get<double>()
                                         : s.def.is_number() ? s.def.get<double>()
                                                             : s.lo);
            const float lo = static_cast<float>(s.lo), hi = static_cast<float>(s.hi);
            const bool changed =
                s.hi - s.lo <= 1000.0
                    ? ImGui::SliderFloat(name, &x, lo, hi, "%.3g", ImGuiSliderFlags_AlwaysClamp)
                    : ImGui::DragFloat(name, &x, std::max(0.01f, std::abs(x) * 0.01f), lo, hi,
                                       "%.4g", ImGuiSliderFlags_AlwaysClamp);
            if (changed) session.set(path, s.lo_open && x <= lo ? json(lo + 1e-3) : json(x));
            tooltip(s);
            break;
        }
        case ParamType::Integer: {
            int x = v && v->is_number_integer() ? v->get<int>() : s.def.get<int>();
            if (!s.choices.empty()) {
                const std::string now = std::to_string(x);
                if (ImGui::BeginCombo(name, now.c_str())) {
                    for (const auto& c : s.choices)
                        if (ImGui::Selectable(c.c_str(), c == now)) session.set(path, std::stoi(c));
                    ImGui::EndCombo();
                }
            } else if (s.hi - s.lo <= 1000.0) {
                if (ImGui::SliderInt(name, &x, static_cast<int>(s.lo), static_cast<int>(s.hi)))
                    session.set(path, x);
            } else if (ImGui::DragInt(name, &x, 1.0f, static_cast<int>(s.lo),
                                      static_cast<int>(s.hi))) {
                session.set(path, x);
            }
            tooltip(s);
            break;
        }
        case ParamType::Boolean: {
            bool b = v && v->is_boolean() ? v->get<bool>() : s.def.get<bool>();
            if (ImGui::Checkbox(name, &b)) session.set(path, b);
            tooltip(s);
            break;
        }
        case ParamType::Choice:
        case ParamType::Tones: {
            const std::string now = v && v->is_string() ? v->get<std::string>()
                                    : v                 ? v->dump()
                                    : s.def.is_string() ? s.def.get<std::string>()
                                                        : "(choose)";
            if (ImGui::BeginCombo(name, now.c_str())) {
                for (const auto& c : s.choices)
                    if (ImGui::Selectable(c.c_str(), c == now)) session.set(path, c);
                ImGui::EndCombo();
            }
            tooltip(s);
            break;
        }
        case ParamType::Flags: {
            std::string now =
                v && v->is_string() ? v->get<std::string>() : s.def.get<std::string>();
            ImGui::TextUnformatted(name);
            tooltip(s);
            for (const auto& c : s.choices) {
                bool on = ("," + now + ",").find("," + c + ",") != std::string::npos;
                ImGui::SameLine();
                if (ImGui::Checkbox(c.c_str(), &on)) {
                    std::string next;
                    for (const auto& d : s.choices) {
                        bool keep =
                            d == c ? on
                                   : ("," + now + ",").find("," + d + ",") != std::string::npos;
                        if (keep) next += (next.empty() ? "" : ",") + d;
                    }
                    if (next.empty()) next = s.def.get<std::string>();
                    session.set(path, next);
                }
            }
            break;
        }
        case ParamType::Text: {
            std::string t = v && v->is_string() ? v->get<std::string>() : "";
            if (ImGui::InputText(name, &t, ImGuiInputTextFlags_EnterReturnsTrue))
                session.set(path, t);
            tooltip(s);
            break;
        }
        case ParamType::Color: {
            float c[4];
            srgb_of(session, v, s.def, c);
            if (ImGui::ColorEdit4(name, c, ImGuiColorEditFlags_AlphaBar))
                session.set(path, hex_of(c));
            tooltip(s);
            break;
        }
        case ParamType::Vec2:
        case ParamType::Vec3: {
            const int n = s.type == ParamType::Vec2 ? 2 : 3;
            float x[3] = {0, 0, 0};
            const json& val = v ? *v : s.def;
            for (int i = 0; i < n; ++i)
                if (val.is_array() && val.size() > static_cast<std::size_t>(i) &&
                    val[i].is_number())
                    x[i] = val[i].get<float>();
            const bool changed =
                n == 2 ? ImGui::DragFloat2(name, x, 0.01f) : ImGui::DragFloat3(name, x, 0.01f);
            if (changed) session.set(path, n == 2 ? json{x[0], x[1]} : json{x[0], x[1], x[2]});
            tooltip(s);
            if (v) {
                ImGui::SameLine();
                if (ImGui::SmallButton("x")) session.unset(path);
            }
            break;
        }
        case ParamType::File: {
            // A built-in, a file beside the style, or typed; inline spec objects are a group.
            std::string now = v && v->is_string() ? v->get<std::string>()
                              : s.def.is_string() ? s.def.get<std::string>()
                                                  : "";
            if (ImGui::BeginCombo(name, now.empty() ? "(none)" : now.c_str())) {
                for (const auto& b : builtins_of(s))
                    if (ImGui::Selectable(b.c_str(), b == now)) session.set(path, b);
                ImGui::Separator();
                for (const auto& f : files_beside(session, s))
                    if (ImGui::Selectable(f.c_str(), f == now)) session.set(path, f);
                if (v && ImGui::Selectable("(default)")) session.unset(path);
                ImGui::EndCombo();
            }
            tooltip(s);
            std::string typed = now;
            ImGui::SameLine();
            ImGui::SetNextItemWidth(120);
            if (ImGui::InputText("##typed", &typed, ImGuiInputTextFlags_EnterReturnsTrue))
                session.set(path, typed);
            break;
        }
        case ParamType::ColorList: {
            json list = v && v->is_array() ? *v : json::array();
            ImGui::TextUnformatted(name);
            tooltip(s);
            for (std::size_t i = 0; i < list.size(); ++i) {
                ImGui::PushID(static_cast<int>(i));
                float c[4];
                srgb_of(session, &list[i], json(), c);
                ImGui::SameLine();
                if (ImGui::ColorEdit4("##c", c, ImGuiColorEditFlags_NoInputs)) {
                    list[i] = hex_of(c);
                    session.set(path, list);
                }
                ImGui::PopID();
            }
            ImGui::SameLine();
            if (ImGui::SmallButton("+")) {
                list.push_back(list.empty() ? json("#808080") : list.back());
                session.set(path, list);
            }
            if (!list.empty()) {
                ImGui::SameLine();
                if (ImGui::SmallButton("-")) {
                    list.erase(list.size() - 1);
                    list.empty() ? session.unset(path) : session.set(path, list);
                }
            }
            break;
        }
        case ParamType::NumberList:
        case ParamType::NumberOrPair: {
            json list = v && v->is_array() ? *v : json::array();
            if (s.type == ParamType::NumberOrPair && !(v && v->is_array())) {
                float x = v && v->is_number() ? v->get<float>() : s.def.get<float>();
                if (ImGui::SliderFloat(name, &x, 0.0f, static_cast<float>(s.hi)))
                    session.set(path, x);
                tooltip(s);
                break;
            }
            ImGui::TextUnformatted(name);
            tooltip(s);
            for (std::size_t i = 0; i < list.size(); ++i) {
                ImGui::PushID(static_cast<int>(i));
                float x = list[i].is_number() ? list[i].get<float>() : 0.0f;
                ImGui::SameLine();
                ImGui::SetNextItemWidth(60);
                if (ImGui::DragFloat("##x", &x, 0.005f, 0.0f, static_cast<float>(s.hi), "%.3f")) {
                    list[i] = x;
                    session.set(path, list);
                }
                ImGui::PopID();
            }
            ImGui::SameLine();
            if (ImGui::SmallButton("+")) {
                list.push_back(list.empty() ? 0.5
                                            : std::min(0.99, list.back().get<double>() + 0.1));
                session.set(path, list);
            }
            if (v) {
                ImGui::SameLine();
                if (ImGui::SmallButton("x")) session.unset(path);
            }
            break;
        }
        default:
            break;
    }
    ImGui::PopID();
}

void group(Session& session, const std::string& schema_group, const json* node,
           const std::string& prefix, int depth);

void member(Session& session, const ParamSpec& s, const json* node, const std::string& prefix,
            int depth) {
    const std::string key = s.key();
    const std::string path = join(prefix, key);
    const json* v = node && node->is_object() && node->contains(key) ? &(*node)[key] : nullptr;
    if (s.type == ParamType::Object || (s.type == ParamType::File && v && v->is_object())) {
        // The renderer's own sections start open (painterly, pattern, detail, …).
        const ImGuiTreeNodeFlags open =
            depth == 0 && !s.renderers.empty() ? ImGuiTreeNodeFlags_DefaultOpen : 0;
        if (ImGui::TreeNodeEx(path.c_str(), open, "%s", key.c_str())) {
            tooltip(s);
            group(session, scene::schema_path_of(path), v, path, depth + 1);
            ImGui::TreePop();
        } else {
            tooltip(s);
        }
    } else if (s.type == ParamType::List) {
        const std::size_t n = v && v->is_array() ? v->size() : 0;
        const ImGuiTreeNodeFlags open =
            !s.renderers.empty() || depth > 0 ? ImGuiTreeNodeFlags_DefaultOpen : 0;
        if (ImGui::TreeNodeEx(path.c_str(), open, "%s (%zu)", key.c_str(), n)) {
            tooltip(s);
            for (std::size_t i = 0; i < n; ++i) {
                const std::string item = path + "[" + std::to_string(i) + "]";
                const bool item_open = ImGui::TreeNodeEx(
                    item.c_str(), i == 0 ? ImGuiTreeNodeFlags_DefaultOpen : 0, "%s", item.c_str());
                ImGui::SameLine();
                ImGui::PushID(item.c_str());
                if (ImGui::SmallButton("remove")) session.unset(item);
                ImGui::PopID();
                if (item_open) {
                    group(session, scene::schema_path_of(item), &(*v)[i], item, depth + 1);
                    ImGui::TreePop();
                }
            }
            if ((s.hi == 0 || static_cast<double>(n) < s.hi) && ImGui::SmallButton("add")) {
                // A new element starts as a copy of the last (or empty): valid at once.
                session.set(path + "[" + std::to_string(n) + "]",
                            n > 0 ? (*v)[n - 1] : json::object());
            }
            ImGui::TreePop();
        } else {
            tooltip(s);
        }
    } else {
        field(session, s, v, path);
    }
}

void group(Session& session, const std::string& schema_group, const json* node,
           const std::string& prefix, int depth) {
    if (depth > 8) return;
    const std::string& renderer = session.style().shading;
    const scene::ParamSpec* self = schema_group.empty() ? nullptr : scene::find_param(schema_group);
    // A group like a list's items (the root for X-Toon, painterly for its layers): once the
    // list is there, the items' keys go inside it and are not offered beside it.
    const bool has_list = node && node->is_object() && node->contains("layers");
    for (const ParamSpec* s : scene::params_in(schema_group)) {
        if (!scene::param_applies(*s, renderer) || s->path == "shading") continue;
        if (s->path == "renderer" || s->path == "name" || s->path == "description") continue;
        const bool borrowed = s->parent() != (self ? self->path : "") &&
                              (schema_group.empty() || s->parent() != schema_group);
        if (borrowed && has_list) continue;
        member(session, *s, node, prefix, depth);
    }
}

}  // namespace

void style_panel(Session& session, PanelState& state) {
    // A scene document's styles: the one the panel edits.
    const auto& names = session.style_names();
    if (names.size() > 1 &&
        ImGui::BeginCombo("scene style", names[session.edited_style()].c_str())) {
        for (std::size_t k = 0; k < names.size(); ++k)
            if (ImGui::Selectable(names[k].c_str(), k == session.edited_style()))
                session.edit_style(names[k]);
        ImGui::EndCombo();
    }
    const json& doc = session.document();
    // Presets, the renderer.
    const std::string title =
        doc.value("name", session.style_file().empty() ? "(style)" : session.style_file());
    if (ImGui::BeginCombo("preset", title.c_str())) {
        for (const auto& n : scene::builtin_style_names())
            if (ImGui::Selectable(n.c_str(), n == title)) session.load_style(n);
        ImGui::EndCombo();
    }
    const std::string& renderer = session.style().shading;
    if (ImGui::BeginCombo("renderer", renderer.c_str())) {
        for (const auto& r : scene::renderer_names())
            if (ImGui::Selectable(r.c_str(), r == renderer)) session.switch_renderer(r);
        ImGui::EndCombo();
    }
    if (const ParamSpec* s = scene::find_param("renderer")) tooltip(*s);
    if (!session.error().empty()) {
        ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.35f, 0.3f, 1.0f));
        ImGui::TextWrapped("%s", session.error().c_str());
        ImGui::PopStyleColor();
    }
    ImGui::Separator();
    ImGui::PushItemWidth(-170.0f);  // room for the parameter names
    group(session, "", &doc, "", 0);
    ImGui::PopItemWidth();
    ImGui::Separator();
    ImGui::SetNextItemWidth(180);
    ImGui::InputText("##save", &state.save_as);
    ImGui::SameLine();
    if (ImGui::Button("save style as")) {
        try {
            session.save_style(state.save_as);
            state.message = "saved " + state.save_as;
        } catch (const Error& e) {
            state.message = e.what();
        }
    }
    if (!state.message.empty()) ImGui::TextWrapped("%s", state.message.c_str());
}

}  // namespace depict::studio
