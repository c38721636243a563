// Overlays: the colour bar, the status bar and the object labels.
#include <fmt/core.h>
#include <imgui.h>

#include <cmath>

#include "app/studio/panels.h"
#include "app/studio/studio.h"
#include "core/geometry/picking.h"
#include "core/viz/colormap.h"

namespace proreff::app {

namespace {

/// A colour bar of `map` from the value at the bottom to the one at the top, with up to two
/// lines of caption under it (wrapped to the slot's width), docked at the top of `slot`.
void drawBar(const Rect& slot, const std::string& map, float bottom, float top,
             const std::string& caption, const std::string& caption2) {
    const bool wide = !caption.empty();
    beginDocked(
        "Colour bar", {slot.x, slot.y, slot.w, std::min(slot.h, kColorBarHeight)},
        ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoInputs | ImGuiWindowFlags_NoScrollbar);
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const ImVec2 o = ImGui::GetCursorScreenPos();
    const float barH = 260.f, barW = 20.f;
    constexpr int kSteps = 64;
    for (int i = 0; i < kSteps; ++i) {
        const float t0 = float(i) / kSteps, t1 = float(i + 1) / kSteps;
        const Eigen::Vector3f c0 = colormap(map, t0), c1 = colormap(map, t1);
        const ImU32 a = ImGui::ColorConvertFloat4ToU32(ImVec4(c0.x(), c0.y(), c0.z(), 1));
        const ImU32 b = ImGui::ColorConvertFloat4ToU32(ImVec4(c1.x(), c1.y(), c1.z(), 1));
        const float y0 = o.y + barH * (1 - t1), y1 = o.y + barH * (1 - t0);
        dl->AddRectFilledMultiColor(ImVec2(o.x, y0), ImVec2(o.x + barW, y1), b, b, a, a);
    }
    const bool fine = std::abs(top - bottom) < 1.f;
    for (int k = 0; k <= 4; ++k) {
        const float t = float(k) / 4.f;
        const float v = bottom + t * (top - bottom);
        const float y = o.y + barH * (1 - t) - 6;
        dl->AddText(ImVec2(o.x + barW + 4, y), IM_COL32(255, 255, 255, 255),
                    (fine && wide ? fmt::format("{:.3f}", v) : fmt::format("{:.2f}", v)).c_str());
    }
    const ImU32 white = IM_COL32(255, 255, 255, 255);
    const float wrap = slot.w - 16.f;
    float y = o.y + barH + 6;
    for (const std::string* line : {&caption, &caption2}) {
        if (line->empty()) continue;
        dl->AddText(ImGui::GetFont(), ImGui::GetFontSize(), ImVec2(o.x, y), white, line->c_str(),
                    nullptr, wrap);
        y += ImGui::CalcTextSize(line->c_str(), nullptr, false, wrap).y + 2;
    }
    ImGui::End();
}

}  // namespace

float drawColorBar(Studio& s, const Rect& slot) {
    Coloring* c = s.coloring();
    if (!s.hasData() || !c) return 0;
    for (int i = 0; i < c->views(s); ++i) {
        const PointQuantity* q = c->quantity(s, i);
        if (!q || q->isColor() || !q->hasValues()) continue;
        const ValueRange r = q->range();
        // Reversed (the cells' D): the lowest value at the bright top.
        drawBar(slot, q->colormap(), q->reversed() ? r.hi : r.lo, q->reversed() ? r.lo : r.hi,
                c->caption(), c->caption2());
        return std::min(slot.h, kColorBarHeight);
    }
    return 0;
}

void drawStatusBar(Studio& s) {
    beginDocked("##status", s.layout().status,
                ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoInputs);
    std::string points;
    if (s.view().pointCount() > 0)
        points = fmt::format(
            " | {} of {} points drawn{}", s.view().visibleCount(), s.view().pointCount(),
            s.viewports().size() > 1 ? fmt::format(" in each of {} views", s.viewports().size())
                                     : "");
    const std::string busy = s.busyWith();
    ImGui::Text("%.1f ms%s | %s | %s%s", s.frameStats().lastMs, points.c_str(),
                s.frameStats().renderer.c_str(), busy.empty() ? "" : (busy + "... | ").c_str(),
                s.state().message.c_str());
    ImGui::End();
}

void drawObjectLabels(Studio& s) {
    const StudioState& st = s.state();
    if (!st.layers.labels || !s.hasData()) return;
    const House& house = s.data().house;
    const Viewport vp = s.viewports().front();
    const Eigen::Matrix4f m =
        st.camera.projection(float(vp.width) / float(vp.height)) * st.camera.view();
    ImDrawList* dl = ImGui::GetBackgroundDrawList();
    const float floorBase = st.floor >= 0 ? s.data().floorBase[size_t(st.floor)] : -1e9f;
    for (const HouseObject& o : house.objects) {
        if (o.category < 0) continue;
        const std::string& name = house.categories[size_t(o.category)].name;
        if (name == "wall" || name == "floor" || name == "ceiling") continue;
        const Eigen::Vector3f c = o.center.cast<float>();
        if (st.floor >= 0 && (c.z() < floorBase - 0.2f || c.z() > floorBase + 2.6f)) continue;
        const auto w = windowPosition(c, m, vp.width, vp.height);
        if (!w) continue;
        dl->AddText(ImVec2(float(vp.x) + w->x, w->y), IM_COL32(255, 235, 120, 255), name.c_str());
    }
}

}  // namespace proreff::app
