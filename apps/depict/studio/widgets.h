#pragma once
//! \file Panel pieces the studio's tools share: an error line, and a file name with a save
//! button that reports what happened.

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <glm/vec4.hpp>
#include <string>

#include "depict/color/spaces.h"
#include "depict/core/error.h"

namespace depict::studio {

//! \brief The window's clear colour, under every view.
inline const ImVec4 kWindowBackground{0.12f, 0.12f, 0.13f, 1.0f};

//! \brief A linear RGBA colour as Dear ImGui's packed sRGB.
inline ImU32 im_color(const glm::vec4& linear) {
    const glm::dvec3 s = color::linear_to_srgb(glm::dvec3(linear));
    return IM_COL32(static_cast<int>(std::clamp(s.r, 0.0, 1.0) * 255),
                    static_cast<int>(std::clamp(s.g, 0.0, 1.0) * 255),
                    static_cast<int>(std::clamp(s.b, 0.0, 1.0) * 255),
                    static_cast<int>(std::clamp(linear.a, 0.0f, 1.0f) * 255));
}

//! \brief The tool's last error, in red (nothing when there is none).
inline void error_line(const std::string& error) {
    if (error.empty()) return;
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.35f, 0.3f, 1.0f));
    ImGui::TextWrapped("%s", error.c_str());
    ImGui::PopStyleColor();
}

//! \brief Undo and redo buttons, each greyed out when there is nothing to undo or redo.
template <class Tool>
void undo_redo(Tool& tool) {
    ImGui::BeginDisabled(!tool.can_undo());
    if (ImGui::Button("undo")) tool.undo();
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::BeginDisabled(!tool.can_redo());
    if (ImGui::Button("redo")) tool.redo();
    ImGui::EndDisabled();
}

//! \brief A file name and a save button: `save(path)` runs on a click; `message` says "saved …"
//! or the error, and is shown under the row. `tooltip` explains the extensions.
template <class Save>
void save_row(std::string& path, std::string& message, const char* tooltip, Save save) {
    ImGui::SetNextItemWidth(180);
    ImGui::InputText("##saveas", &path);
    ImGui::SameLine();
    if (ImGui::Button("save")) {
        try {
            save(path);
            message = "saved " + path;
        } catch (const Error& e) {
            message = e.what();
        }
    }
    if (tooltip && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tooltip);
    if (!message.empty()) ImGui::TextWrapped("%s", message.c_str());
}

}  // namespace depict::studio
