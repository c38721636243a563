// The pick inspector: what the studio knows of the picked point (where it is, the object and
// room it lies in, the viewpoint that saw it, each field's prediction there, its cell's D per
// level).
#include <fmt/core.h>
#include <imgui.h>

#include <cmath>

#include "app/studio/explore_mode.h"
#include "app/studio/panels.h"
#include "app/studio/studio.h"
#include "core/matterport/house_lookup.h"

namespace proreff::app {

std::string pickPlace(const Studio& s) {
    const auto& pick = s.state().pick;
    if (!pick) return "";
    const House& house = s.data().house;
    const Eigen::Vector3d p = pick->position.cast<double>();
    std::string out;
    if (const int o = objectAt(house, p); o >= 0) {
        const int c = house.objects[size_t(o)].category;
        out = fmt::format("on {} (object {})",
                          c >= 0 ? house.categories[size_t(c)].name : std::string("an object"), o);
    }
    if (const int r = regionAt(house, p); r >= 0)
        out += fmt::format("{}in the {} (region {})", out.empty() ? "" : ", ",
                           regionName(house.regions[size_t(r)].label), r);
    return out;
}

void drawPickInspector(Studio& s, const ExploreMode& explore, const Rect& slot) {
    const auto& pick = s.state().pick;
    if (!pick) return;
    beginDocked("Picked point", slot);
    const size_t i = pick->index;
    ImGui::Text("point %zu at (%.2f, %.2f, %.2f)", i, pick->position.x(), pick->position.y(),
                pick->position.z());
    if (const std::string place = pickPlace(s); !place.empty())
        ImGui::TextUnformatted(place.c_str());
    ImGui::Text("seen from viewpoint %s", pick->viewpoint.c_str());
    for (size_t f = 0; f < s.fields().size(); ++f) {
        const PredictionColoring& prediction = explore.prediction();
        const PointQuantity* pred = prediction.values(f);
        if (!pred || i >= pred->scalars().size()) {
            ImGui::TextDisabled("%s: computing", s.fields()[f].label.c_str());
            continue;
        }
        ImGui::Text("%s: predicted vs observed here %.3f", s.fields()[f].label.c_str(),
                    pred->scalars()[i]);
        const PredictionStats& stats = prediction.stats()[f];
        ImGui::TextDisabled("  mean %.3f over %zu points within %.1f m", stats.mean, stats.points,
                            s.state().radius);
    }
    if (const CellLevelScores* cells = explore.cells().scores())
        for (size_t l = 0; l < cells->points.size(); ++l)
            if (i < cells->points[l].size()) {
                const float d = cells->points[l][i];
                if (std::isfinite(d))
                    ImGui::Text("cell D at r = %.1f m: %.3f", cells->radii[l], d);
                else
                    ImGui::TextDisabled("cell at r = %.1f m: not scored", cells->radii[l]);
            }
    if (ImGui::Button("Clear pick (Esc)")) act(s, [&] { s.explore().clearPick(s); });
    ImGui::End();
}

}  // namespace proreff::app
