// Studio: the UI of one frame: the mode's panels, viewport titles and the status bar. An action
// that fails in the UI shows its message in the status bar instead of ending the studio.
#include <fmt/core.h>
#include <imgui.h>
#include <imgui_internal.h>

#include <algorithm>
#include <string_view>

#include "app/studio/file_dialog.h"
#include "app/studio/panels.h"
#include "app/studio/studio.h"
#include "app/studio/studio_keys.h"

namespace proreff::app {

void Studio::drawUi() {
    try {
        mode().drawPanels(*this);
    } catch (const std::exception& e) {
        notify(fmt::format("error: {}", e.what()));
    }
    const StudioLayout l = layout();
    ImDrawList* fg = ImGui::GetBackgroundDrawList();
    for (size_t i = 0; i < l.views.size(); ++i) {
        const Rect& view = l.views[i];
        if (mode().drawsScene()) uiBoxes_.push_back({fmt::format("view: {}", i), view, ""});
        const std::string title = mode().viewportTitle(*this, int(i));
        if (title.empty()) continue;
        // Wrapped to the view's width, so two views' titles never run into each other.
        const float wrap = std::max(40.f, view.w - 28.f);
        const ImVec2 at(view.x + 10.f, view.y + 8.f);
        const ImVec2 size = ImGui::CalcTextSize(title.c_str(), nullptr, false, wrap);
        const Rect box{at.x - 4, at.y - 2, size.x + 8, size.y + 4};
        fg->AddRectFilled(ImVec2(box.x, box.y), ImVec2(box.right(), box.bottom()),
                          IM_COL32(0, 0, 0, 160));
        fg->AddText(ImGui::GetFont(), ImGui::GetFontSize(), at, IM_COL32(255, 255, 255, 255),
                    title.c_str(), nullptr, wrap);
        uiBoxes_.push_back({fmt::format("title: {}", i), box, ""});
    }
    drawStatusBar(*this);
    drawHelpOverlay(*this);
    // Last: ImGui 1.86 asserts when a window begins after a modal popup in the same frame.
    try {
        fileDialog_->draw(*this);
    } catch (const std::exception& e) {
        notify(fmt::format("error: {}", e.what()));
    }
    constexpr ImGuiWindowFlags kTransient =
        ImGuiWindowFlags_Popup | ImGuiWindowFlags_Tooltip | ImGuiWindowFlags_ChildWindow;
    for (const ImGuiWindow* w : ImGui::GetCurrentContext()->Windows) {
        if (!w->Active || w->Hidden || (w->Flags & kTransient) ||
            std::string_view(w->Name).substr(0, 7) == "Debug##")
            continue;
        uiBoxes_.push_back(
            {fmt::format("panel: {}", w->Name), {w->Pos.x, w->Pos.y, w->Size.x, w->Size.y}, ""});
    }
}

}  // namespace proreff::app

namespace proreff::app {

void beginDocked(const char* name, const Rect& slot, int extraFlags) {
    ImGui::SetNextWindowPos(ImVec2(slot.x, slot.y), ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(slot.w, slot.h), ImGuiCond_Always);
    ImGui::Begin(name, nullptr,
                 ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                     ImGuiWindowFlags_NoSavedSettings | extraFlags);
}

void act(Studio& studio, const std::function<void()>& action) {
    try {
        action();
    } catch (const std::exception& e) {
        studio.notify(fmt::format("error: {}", e.what()));
    }
}

}  // namespace proreff::app
