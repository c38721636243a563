// The colour panel: colouring, colour map and range, the text query, the pick, the fields, the
// cells colouring (panels_cells.cpp).
#include <fmt/core.h>
#include <imgui.h>

#include <array>
#include <cstring>

#include "app/studio/panels.h"
#include "app/studio/studio.h"
#include "core/viz/colormap.h"

namespace proreff::app {

void drawHeatmapPanel(Studio& s) {
    if (!s.hasData()) return;
    ImGui::SetNextWindowPos(ImVec2(8, 436), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(300, 250), ImGuiCond_FirstUseEver);
    ImGui::Begin("Colour");
    const StudioState& st = s.state();
    const char* current = colorModeName(st.color);
    if (ImGui::BeginCombo("colour by", current)) {
        for (const auto& n : colorModeNames()) {
            if (ImGui::Selectable(n.c_str(), n == current))
                act(s, [&] { s.setColorMode(*parseColorMode(n)); });
        }
        ImGui::EndCombo();
    }
    drawCellControls(s);
    if (ImGui::BeginCombo("colour map", st.colormap.c_str())) {
        for (const auto& n : knownColormaps())
            if (ImGui::Selectable(n.c_str(), n == st.colormap)) act(s, [&] { s.setColormap(n); });
        ImGui::EndCombo();
    }
    float lo = st.rangeLo, hi = st.rangeHi;
    if (ImGui::DragFloatRange2("range", &lo, &hi, 0.005f, -1.f, 1.f, "%.3f", "%.3f") && lo < hi)
        act(s, [&] { s.setRange(lo, hi); });
    float size = st.pointSize;
    if (ImGui::SliderFloat("point size", &size, 1.f, 8.f, "%.0f"))
        act(s, [&] { s.setPointSize(size); });

    ImGui::Separator();
    static std::array<char, 128> query{};
    if (ImGui::IsWindowAppearing() && !st.queryText.empty())
        std::strncpy(query.data(), st.queryText.c_str(), query.size() - 1);
    const bool enter =
        ImGui::InputText("query", query.data(), query.size(), ImGuiInputTextFlags_EnterReturnsTrue);
    ImGui::SameLine();
    if ((ImGui::Button("search") || enter) && query[0] != 0)
        act(s, [&] { s.setQuery(query.data()); });
    if (st.pick) {
        const PickedPoint& p = *st.pick;
        ImGui::Text("picked %zu at (%.2f, %.2f, %.2f)", p.index, p.position.x(), p.position.y(),
                    p.position.z());
        ImGui::Text("viewpoint %s", p.viewpoint.c_str());
        if (ImGui::Button("clear pick")) act(s, [&] { s.clearPick(); });
    } else {
        ImGui::TextDisabled("click a point to pick it");
    }
    if (!s.fields().empty()) {
        ImGui::Separator();
        for (const auto& f : s.fields()) ImGui::BulletText("%s", f.label.c_str());
        float r = st.radius;
        if (ImGui::SliderFloat("radius (m)", &r, 0.5f, 8.f, "%.1f"))
            act(s, [&] { s.setRadius(r); });
    }
    ImGui::End();
}

}  // namespace proreff::app
