// The colour panel: the colouring, its controls (the cells': panels_cells.cpp), the shown
// quantity's colour map, range and histogram, the text query, the pick, the fields.
#include <fmt/core.h>
#include <imgui.h>

#include <algorithm>
#include <array>
#include <cfloat>
#include <cstring>

#include "app/studio/explore_mode.h"
#include "app/studio/panels.h"
#include "app/studio/scene_actions.h"
#include "app/studio/studio.h"
#include "core/viz/colormap.h"

namespace proreff::app {

void drawHeatmapPanel(Studio& s, const Rect& slot) {
    if (!s.hasData()) return;
    beginDocked("Colour", slot);
    const StudioState& st = s.state();
    Coloring* shown = s.coloring();
    if (ImGui::BeginCombo("colour by", shown ? shown->name() : "")) {
        for (Coloring* c : s.mode().colorings()) {
            if (ImGui::Selectable(c->name(), c == shown)) act(s, [&] { s.setColoring(c->name()); });
        }
        ImGui::EndCombo();
    }
    if (shown) shown->drawControls(s);
    drawQuantityControls(s);
    float size = st.pointSize;
    if (ImGui::SliderFloat("point size", &size, 1.f, 8.f, "%.0f"))
        act(s, [&] { setPointSize(s, size); });

    ImGui::Separator();
    static std::array<char, 128> query{};
    if (ImGui::IsWindowAppearing() && !st.queryText.empty())
        std::strncpy(query.data(), st.queryText.c_str(), query.size() - 1);
    // The box leaves room for its label and the button, so neither is cut at any column width.
    const ImGuiStyle& style = ImGui::GetStyle();
    const float button = ImGui::CalcTextSize("search").x + 2 * style.FramePadding.x;
    ImGui::SetNextItemWidth(std::max(40.f, ImGui::GetContentRegionAvail().x - button -
                                               ImGui::CalcTextSize("query").x -
                                               2 * style.ItemInnerSpacing.x - style.ItemSpacing.x));
    const bool enter =
        ImGui::InputText("query", query.data(), query.size(), ImGuiInputTextFlags_EnterReturnsTrue);
    ImGui::SameLine();
    if ((ImGui::Button("search") || enter) && query[0] != 0)
        act(s, [&] { s.explore().setQuery(s, query.data()); });
    if (st.pick) {
        const PickedPoint& p = *st.pick;
        ImGui::Text("picked %zu at (%.2f, %.2f, %.2f)", p.index, p.position.x(), p.position.y(),
                    p.position.z());
        ImGui::Text("viewpoint %s", p.viewpoint.c_str());
        if (ImGui::Button("clear pick")) act(s, [&] { s.explore().clearPick(s); });
    } else {
        ImGui::TextDisabled("click a point to pick it");
    }
    if (!s.fields().empty()) {
        ImGui::Separator();
        for (const auto& f : s.fields()) ImGui::BulletText("%s", f.label.c_str());
        float r = st.radius;
        if (ImGui::SliderFloat("radius (m)", &r, 0.5f, 8.f, "%.1f"))
            act(s, [&] { s.explore().setRadius(s, r); });
    }
    ImGui::End();
}

void drawQuantityControls(Studio& s) {
    Coloring* c = s.coloring();
    if (!c) return;
    const std::vector<PointQuantity*> qs = c->shownQuantities(s);
    if (qs.empty() || qs.front()->isColor()) return;
    const PointQuantity& q = *qs.front();
    if (ImGui::BeginCombo("colour map", q.colormap().c_str())) {
        for (const auto& n : knownColormaps())
            if (ImGui::Selectable(n.c_str(), n == q.colormap()))
                act(s, [&] { c->setColormap(s, n); });
        ImGui::EndCombo();
    }
    ImGui::TextUnformatted("range");
    for (RangeFit fit : {RangeFit::Auto, RangeFit::Percentile, RangeFit::Manual}) {
        ImGui::SameLine();
        if (ImGui::RadioButton(rangeFitName(fit), q.fit() == fit))
            act(s, [&] {
                if (fit == RangeFit::Manual)
                    c->setRange(s, q.range().lo, q.range().hi);
                else
                    c->setRangeFit(s, fit);
            });
    }
    float lo = q.range().lo, hi = q.range().hi;
    const float speed = std::max(1e-4f, 0.005f * (hi - lo));
    if (ImGui::DragFloatRange2("##range", &lo, &hi, speed, 0.f, 0.f, "%.3f", "%.3f") && lo < hi)
        act(s, [&] { c->setRange(s, lo, hi); });
    const std::vector<uint32_t>& h = q.histogram();
    if (!h.empty()) {
        std::vector<float> bins(h.begin(), h.end());
        if (q.reversed()) std::reverse(bins.begin(), bins.end());  // as the colours run
        ImGui::PlotHistogram("##histogram", bins.data(), int(bins.size()), 0, q.name().c_str(), 0.f,
                             FLT_MAX, ImVec2(0, 56));
    }
}

}  // namespace proreff::app
