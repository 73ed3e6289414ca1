#pragma once
//! \file Panel pieces the studio's tools share: an error line, and a file name with a save
//! button that reports what happened.

#include <imgui.h>
#include <imgui_stdlib.h>

#include <string>

#include "depict/core/error.h"

namespace depict::studio {

//! \brief The tool's last error, in red (nothing when there is none).
inline void error_line(const std::string& error) {
    if (error.empty()) return;
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.35f, 0.3f, 1.0f));
    ImGui::TextWrapped("%s", error.c_str());
    ImGui::PopStyleColor();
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
