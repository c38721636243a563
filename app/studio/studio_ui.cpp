// Studio: the UI of one frame: the mode's panels, viewport titles and the status bar. An action
// that fails in the UI shows its message in the status bar instead of ending the studio.
#include <fmt/core.h>
#include <imgui.h>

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
    const auto vps = viewports();
    ImDrawList* fg = ImGui::GetBackgroundDrawList();
    for (size_t i = 0; i < vps.size(); ++i) {
        const std::string title = mode().viewportTitle(*this, int(i));
        if (title.empty()) continue;
        const ImVec2 at(float(vps[i].x) + 10.f, 8.f);
        const ImVec2 size = ImGui::CalcTextSize(title.c_str());
        fg->AddRectFilled(ImVec2(at.x - 4, at.y - 2), ImVec2(at.x + size.x + 4, at.y + size.y + 2),
                          IM_COL32(0, 0, 0, 160));
        fg->AddText(at, IM_COL32(255, 255, 255, 255), title.c_str());
    }
    drawStatusBar(*this);
    drawHelpOverlay(*this);
    // Last: ImGui 1.86 asserts when a window begins after a modal popup in the same frame.
    try {
        fileDialog_->draw(*this);
    } catch (const std::exception& e) {
        notify(fmt::format("error: {}", e.what()));
    }
}

}  // namespace proreff::app

namespace proreff::app {

void act(Studio& studio, const std::function<void()>& action) {
    try {
        action();
    } catch (const std::exception& e) {
        studio.notify(fmt::format("error: {}", e.what()));
    }
}

}  // namespace proreff::app
