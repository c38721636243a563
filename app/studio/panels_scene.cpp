// The scene panel: mode, scan, encoder, floors, layers, viewpoints.
#include <fmt/core.h>
#include <imgui.h>

#include <algorithm>

#include "app/studio/explore_mode.h"
#include "app/studio/file_dialog.h"
#include "app/studio/panels.h"
#include "app/studio/scene_actions.h"
#include "app/studio/studio.h"
#include "app/studio/studio_keys.h"

namespace proreff::app {

namespace {

/// A combo over names; calls pick(name) when the user chooses another one.
template <typename Fn>
void nameCombo(const char* label, const std::string& current, const std::vector<std::string> names,
               Fn pick) {  // a copy: pick may reload
    if (!ImGui::BeginCombo(label, current.c_str())) return;
    for (const auto& n : names) {
        const bool selected = n == current;
        if (ImGui::Selectable(n.c_str(), selected) && !selected) pick(n);
    }
    ImGui::EndCombo();
}

}  // namespace

void drawFloorSelector(Studio& s) {
    if (!s.hasData()) return;
    const int floor = s.state().floor;
    if (ImGui::RadioButton("all floors", floor < 0)) act(s, [&] { setFloor(s, -1); });
    for (int f = 0; f < s.data().floorCount(); ++f) {
        ImGui::SameLine();
        if (ImGui::RadioButton(fmt::format("{}", f).c_str(), floor == f))
            act(s, [&] { setFloor(s, f); });
    }
}

void drawOpenButtons(Studio& s) {
    const StudioOptions& o = s.options();
    auto start = [&](const std::filesystem::path& p, const std::filesystem::path& fallback) {
        return p.empty() ? fallback : p;
    };
    if (ImGui::Button("Open data...")) s.fileDialog().open(OpenKind::Data, start(o.data, {}));
    ImGui::SameLine();
    if (ImGui::Button("field...")) s.fileDialog().open(OpenKind::Field, start(o.model, o.data));
    ImGui::SameLine();
    if (ImGui::Button("base..."))
        s.fileDialog().open(OpenKind::BaseField, start(o.base, start(o.model, o.data)));
    ImGui::SameLine();
    if (ImGui::Button("run...")) s.fileDialog().open(OpenKind::Runs, start(o.runs, o.data));
    // Export what is shown, into the working folder (the status bar names the file).
    for (const char* ext : {"ply", "pcd"}) {
        if (ImGui::Button(fmt::format("Export .{}", ext).c_str()) && s.hasData()) {
            const std::string file =
                fmt::format("proreff_{}_{}.{}", s.data().scan, s.frameStats().frames, ext);
            act(s, [&] { s.explore().exportCloud(s, file); });
        }
        ImGui::SameLine();
    }
    ImGui::NewLine();
    if (ImGui::Button("Screenshot (P)")) s.requestScreenshot(screenshotName());
    ImGui::SameLine();
    if (ImGui::Button("Keys (F1)")) s.state().help = !s.state().help;
}

void drawScenePanel(Studio& s, const Rect& slot) {
    beginDocked("Scene", slot);
    std::vector<std::string> modes;
    for (const auto& m : s.modes()) modes.push_back(m->name());
    nameCombo("mode", s.mode().name(), modes,
              [&](const std::string& n) { act(s, [&] { s.setMode(n); }); });
    drawOpenButtons(s);
    if (!s.hasData()) {
        ImGui::TextWrapped(
            "No data folder: open one above, or start with `proreff view --data "
            "DATA`.");
        ImGui::End();
        return;
    }
    const SceneData& d = s.data();
    nameCombo("scan", d.scan, d.folder.scans,
              [&](const std::string& n) { act(s, [&] { s.selectScan(n); }); });
    nameCombo("encoder", d.encoder.empty() ? "(none)" : d.encoder, d.encoders,
              [&](const std::string& n) { act(s, [&] { s.selectEncoder(n); }); });
    ImGui::Text("%zu viewpoints, %zu points", d.viewpoints.size(), d.positions.size());

    drawFloorSelector(s);
    bool cut = s.state().cutCeiling;
    float height = s.state().cutHeight;
    const bool cutChanged = ImGui::Checkbox("cut at", &cut);
    ImGui::SameLine();
    // The slider takes what the line has left after its label, so the label is never cut.
    ImGui::SetNextItemWidth(std::max(50.f, ImGui::GetContentRegionAvail().x -
                                               ImGui::CalcTextSize("m above floor").x -
                                               ImGui::GetStyle().ItemInnerSpacing.x));
    const bool heightChanged = ImGui::SliderFloat("m above floor", &height, 0.3f, 4.f, "%.1f");
    if (cutChanged || heightChanged) act(s, [&] { setCeilingCut(s, cut, height); });

    ImGui::Separator();
    Layers layers = s.state().layers;
    for (const auto& name : layerNames()) {
        bool* on = layerByName(layers, name);
        if (ImGui::Checkbox(name.c_str(), on)) act(s, [&] { setLayer(s, name, *on); });
        if (name != "points" && name != "labels") ImGui::SameLine();
    }
    if (ImGui::Button("frame all")) act(s, [&] { frameAll(s); });

    ImGui::Separator();
    ImGui::TextUnformatted("viewpoints (click: fly to)");
    if (ImGui::BeginListBox("##viewpoints", ImVec2(-1, 140))) {
        for (size_t i = 0; i < d.viewpoints.size(); ++i) {
            const auto& vp = d.viewpoints[i];
            const std::string label = fmt::format("{}  (floor {})", vp.id, d.floors[i]);
            const bool picked = s.state().pick && s.state().pick->viewpoint == vp.id;
            if (ImGui::Selectable(label.c_str(), picked)) act(s, [&] { flyTo(s, vp.id); });
        }
        ImGui::EndListBox();
    }
    ImGui::End();
}

}  // namespace proreff::app
