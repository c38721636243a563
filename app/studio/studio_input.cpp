// Studio: mouse control of the shared camera in a window (left drag orbit, right or middle drag
// pan, wheel zoom, left click without dragging picks; a double click picks once). Scripts call
// the same Studio methods.
#include <imgui.h>

#include <cmath>

#include "app/studio/explore_mode.h"
#include "app/studio/panels.h"
#include "app/studio/studio.h"
#include "app/studio/studio_keys.h"

namespace proreff::app {

void Studio::handleMouse() {
    ImGuiIO& io = ImGui::GetIO();
    const bool overUi = io.WantCaptureMouse;
    OrbitCamera& cam = state_.camera;
    if (ImGui::IsMouseClicked(ImGuiMouseButton_Left) && !overUi) {
        dragging_ = true;
        dragDistance_ = 0;
        // A double click picks once: its first click may split the view (the fields side by
        // side), so the second would land on another point.
        secondClick_ = ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left);
    }
    if (dragging_ && ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
        const ImVec2 d = io.MouseDelta;
        dragDistance_ += std::abs(d.x) + std::abs(d.y);
        cam.orbit(-d.x * 0.008f, d.y * 0.008f);
    }
    if (dragging_ && ImGui::IsMouseReleased(ImGuiMouseButton_Left)) {
        dragging_ = false;
        if (dragDistance_ < 3.f && !secondClick_)
            explore_->pickPixel(*this, io.MousePos.x, io.MousePos.y);
    }
    if (overUi) return;
    for (ImGuiMouseButton b : {ImGuiMouseButton_Right, ImGuiMouseButton_Middle}) {
        if (ImGui::IsMouseDown(b)) {
            const float h = std::max(1.f, io.DisplaySize.y);
            cam.pan(-io.MouseDelta.x / h, io.MouseDelta.y / h);
        }
    }
    if (io.MouseWheel != 0.f) cam.zoom(std::pow(0.88f, io.MouseWheel));
}

void Studio::handleKeys() {
    if (ImGui::GetIO().WantTextInput) return;
    for (const Shortcut& k : studioShortcuts())
        if (ImGui::IsKeyPressed(k.key, false)) act(*this, [&] { runShortcut(*this, k.key); });
}

}  // namespace proreff::app
