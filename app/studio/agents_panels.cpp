// The agents mode's ImGui panels: the controls (challenge, Step, Play/Pause, speed, Reset, the
// timeline) and one inspector per agent with its latest decision and a sortable table of cells.
#include <fmt/core.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "app/studio/agents_mode.h"
#include "app/studio/panels.h"
#include "app/studio/studio.h"
#include "core/search/agent_factory.h"
#include "core/search/episode_replay.h"

namespace proreff::app {

namespace {

std::string costs(const std::vector<double>& v) {
    std::string out;
    for (double c : v) out += fmt::format("{}{:.3f}", out.empty() ? "" : " ", c);
    return out.empty() ? "-" : out;
}

/// The cell's best (lowest) score over its levels; +inf when unscored.
double bestScore(const CellScore& c) {
    double best = INFINITY;
    for (double v : c.score)
        if (std::isfinite(v)) best = std::min(best, v);
    return best;
}

void cellTable(const DecisionInfo& info) {
    if (info.cells.empty()) {
        ImGui::TextDisabled("no cells scored");
        return;
    }
    const ImGuiTableFlags flags = ImGuiTableFlags_Sortable | ImGuiTableFlags_RowBg |
                                  ImGuiTableFlags_Borders | ImGuiTableFlags_ScrollY |
                                  ImGuiTableFlags_SizingFixedFit;
    if (!ImGui::BeginTable("cells", 5, flags, ImVec2(0, 160))) return;
    ImGui::TableSetupScrollFreeze(0, 1);
    ImGui::TableSetupColumn("#", ImGuiTableColumnFlags_DefaultSort);
    ImGui::TableSetupColumn("centre", ImGuiTableColumnFlags_NoSort);
    ImGui::TableSetupColumn("points");
    ImGui::TableSetupColumn("visited");
    ImGui::TableSetupColumn("best score");
    ImGui::TableHeadersRow();
    std::vector<int> order(info.cells.size());
    std::iota(order.begin(), order.end(), 0);
    if (const ImGuiTableSortSpecs* specs = ImGui::TableGetSortSpecs(); specs && specs->SpecsCount) {
        const int column = specs->Specs[0].ColumnIndex;
        const bool up = specs->Specs[0].SortDirection == ImGuiSortDirection_Ascending;
        auto key = [&](int i) -> double {
            const CellScore& c = info.cells[size_t(i)];
            switch (column) {
                case 2:
                    return c.points;
                case 3:
                    return c.visited ? 1 : 0;
                case 4:
                    return bestScore(c);
                default:
                    return i;
            }
        };
        std::stable_sort(order.begin(), order.end(),
                         [&](int a, int b) { return up ? key(a) < key(b) : key(a) > key(b); });
    }
    for (int i : order) {
        const CellScore& c = info.cells[size_t(i)];
        ImGui::TableNextRow();
        const bool chosen = i == info.chosenCell;
        ImGui::TableNextColumn();
        if (chosen) {
            ImGui::TextColored(ImVec4(1, 0.8f, 0.2f, 1), "%d*", i);
        } else {
            ImGui::Text("%d", i);
        }
        ImGui::TableNextColumn();
        ImGui::Text("%.1f %.1f %.1f", c.center.x(), c.center.y(), c.center.z());
        ImGui::TableNextColumn();
        ImGui::Text("%d", c.points);
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(c.visited ? "yes" : "no");
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(c.score.empty() ? "-" : costs(c.score).c_str());
    }
    ImGui::EndTable();
}

}  // namespace

void AgentsMode::drawAgentPicker(Studio& s) {
    // Live: any known agent; replay: every agent the run holds for this challenge.
    const std::vector<std::string> choices = replaying() ? runAgents() : knownAgentNames();
    if (!ImGui::CollapsingHeader(
            fmt::format("agents ({} of {})###agentpicker", tracks().size(), choices.size()).c_str(),
            ImGuiTreeNodeFlags_DefaultOpen))
        return;
    std::string shown =
        std::to_string(session_.challengeIndex()) + (replaying() ? " replay:" : " live:");
    for (const AgentRun& t : tracks()) shown += " " + (replaying() ? t.replay.agent : t.name);
    if (pickedFor_ != shown) {  // what is shown changed: the ticks say what is shown
        picked_.clear();
        for (const AgentRun& t : tracks()) picked_.insert(replaying() ? t.replay.agent : t.name);
        pickedFor_ = shown;
    }
    std::vector<std::string> names;
    for (size_t k = 0; k < choices.size(); ++k) {
        bool on = picked_.count(choices[k]) > 0;
        if (k % 3) ImGui::SameLine();
        if (ImGui::Checkbox(choices[k].c_str(), &on)) {
            if (on)
                picked_.insert(choices[k]);
            else
                picked_.erase(choices[k]);
        }
        if (on) names.push_back(choices[k]);
    }
    const size_t least = replaying() ? 1 : 2;
    ImGui::BeginDisabled(busy() || names.size() < least || names.size() > kMaxAgentsShown);
    if (ImGui::Button("Show these")) act(s, [&] { setAgents(s, names); });
    ImGui::EndDisabled();
    if (names.size() > kMaxAgentsShown) {
        ImGui::SameLine();
        ImGui::TextDisabled("at most %zu side by side", kMaxAgentsShown);
    }
    if (replaying()) {
        ImGui::SameLine();
        if (ImGui::Button("Run these live")) act(s, [&] { live(s); });
        if (ImGui::IsItemHovered())
            ImGui::SetTooltip("the shown agents decide again, live, with the run's seed");
    } else {
        int runSeed = int(seed());
        ImGui::SetNextItemWidth(100);
        if (ImGui::InputInt("seed", &runSeed, 1, 10, ImGuiInputTextFlags_EnterReturnsTrue) &&
            runSeed >= 0)
            act(s, [&] { setSeed(s, uint64_t(runSeed)); });
    }
}

void AgentsMode::drawControls(Studio& s, const Rect& slot) {
    beginDocked("Agents", slot);
    if (ImGui::BeginCombo("mode", s.mode().name())) {
        for (const auto& m : s.modes())
            if (ImGui::Selectable(m->name(), m.get() == &s.mode()))
                act(s, [&] { s.setMode(m->name()); });
        ImGui::EndCombo();
    }
    if (!opened()) {
        ImGui::TextWrapped(
            "Open with `proreff view --data DATA --challenges C.json --agents a,b` or "
            "`--runs RUNS`.");
        ImGui::End();
        return;
    }
    const Challenge* c = challenge();
    if (ImGui::BeginCombo("challenge", c ? c->id.c_str() : "")) {
        for (const Challenge& o : challenges())
            if (ImGui::Selectable(o.id.c_str(), c && o.id == c->id)) {
                const std::string id = o.id;
                act(s, [&] { selectChallenge(s, id); });
                break;
            }
        ImGui::EndCombo();
    }
    c = challenge();
    if (c)
        ImGui::Text("find %s from %s%s", c->target.c_str(), c->start.c_str(),
                    c->multiFloor ? " (other floor)" : "");
    ImGui::TextUnformatted(replaying() ? "replay of a run (no agent runs)" : "live agents");
    drawAgentPicker(s);
    if (ImGui::Button("Step")) act(s, [&] { step(s, 1, false); });
    ImGui::SameLine();
    if (ImGui::Button("Run")) act(s, [&] { runAll(s, false); });
    ImGui::SameLine();
    if (ImGui::Button(playing ? "Pause" : "Play")) playing = !playing;
    ImGui::SameLine();
    if (ImGui::Button("Reset")) act(s, [&] { reset(s); });
    ImGui::SliderFloat("steps/s", &speed, 0.25f, 20.f, "%.2f");
    int t = timeline();
    if (ImGui::SliderInt("timeline", &t, 0, std::max(1, maxStep())))
        act(s, [&] { setTimeline(s, t); });
    ImGui::Separator();
    drawFloorSelector(s);
    const bool cells = s.coloring() == cellsColoring_.get();
    ImGui::TextUnformatted("colour");
    for (Coloring* c : colorings()) {
        ImGui::SameLine();
        if (ImGui::RadioButton(c->name(), s.coloring() == c))
            act(s, [&] { s.setColoring(c->name()); });
    }
    if (ImGui::CollapsingHeader("colour map and range")) drawQuantityControls(s);
    if (cells) {
        drawLevelSelector(s);
        ImGui::TextDisabled("Wasserstein D: low (bright) = promising");
        ImGui::TextDisabled("grey: cell not scored");
    }
    if (!tracks().empty() && ImGui::CollapsingHeader("legend", ImGuiTreeNodeFlags_DefaultOpen)) {
        ImDrawList* dl = ImGui::GetWindowDrawList();
        for (const LegendEntry& e : legend()) {
            const ImVec2 p = ImGui::GetCursorScreenPos();
            const float h = ImGui::GetTextLineHeight();
            const ImU32 c =
                ImGui::ColorConvertFloat4ToU32(ImVec4(e.color.x(), e.color.y(), e.color.z(), 1.f));
            if (e.disc)
                dl->AddCircleFilled(ImVec2(p.x + 9, p.y + h / 2), 5.f, c);
            else
                dl->AddLine(ImVec2(p.x, p.y + h / 2), ImVec2(p.x + 18, p.y + h / 2), c, 3.f);
            ImGui::Dummy(ImVec2(24, h));
            ImGui::SameLine();
            ImGui::TextWrapped("%s", e.text.c_str());
        }
    }
    ImGui::End();

    if (playing) {
        playClock_ += ImGui::GetIO().DeltaTime * speed;
        bool allDone = true;
        for (const AgentRun& tr : tracks()) allDone &= tr.done();
        while (playClock_ >= 1.f && playing) {
            playClock_ -= 1.f;
            if (allDone && timeline() >= maxStep()) {
                playing = false;
                break;
            }
            act(s, [&] {
                if (replaying() || timeline() < maxStep())
                    setTimeline(s, timeline() + 1);
                else if (!busy())
                    step(s, 1, false);
            });
        }
    }
}

void AgentsMode::drawAgentPanel(Studio& s, size_t i, const Rect& slot) {
    const AgentRun& t = tracks()[i];
    const Episode& e = t.episode();
    beginDocked(fmt::format("{}##agent{}", t.name, i).c_str(), slot);
    const int shown = clampSteps(e, timeline());
    ImGui::Text("decision %d of %zu, path %zu viewpoints", shown, e.decisions.size(),
                pathPrefix(e, timeline()).size());
    if (t.done() && shown >= int(e.decisions.size()))
        ImGui::Text("%s: %s, SPL %.2f", e.success ? "success" : "failed", e.stopReason.c_str(),
                    e.spl);
    if (const StepRecord* d = lastDecision(e, timeline())) {
        const DecisionInfo& info = d->info;
        const bool above = info.bestSimilarity > e.tau;
        ImGui::Text("at %s -> %s", d->at.c_str(), d->to.empty() ? "(stop)" : d->to.c_str());
        ImGui::Text("mode %s", info.mode.c_str());
        ImGui::TextColored(above ? ImVec4(0.4f, 1, 0.4f, 1) : ImVec4(1, 1, 1, 1),
                           "best similarity %.3f %s tau %.2f", info.bestSimilarity,
                           above ? ">" : "<=", e.tau);
        ImGui::Text("level %d, chosen cell %d", info.level, info.chosenCell);
        ImGui::Text("costs per level: %s", costs(info.levelCosts).c_str());
        ImGui::Text("running best: %s", costs(info.runningBest).c_str());
        cellTable(info);
    } else {
        ImGui::TextDisabled("no decision yet");
    }
    ImGui::End();
}

DockNeeds AgentsMode::dock(const Studio&) const {
    return {kPanelColumn, opened() ? kBarColumn : 0.f, tracks().empty() ? 0.f : kAgentStrip};
}

void AgentsMode::drawPanels(Studio& s) {
    act(s, [&] { poll(s); });
    const StudioLayout l = s.layout();
    drawControls(s, l.left);
    if (opened()) drawColorBar(s, l.right);
    syncViews();
    for (size_t i = 0; i < tracks().size() && i < l.under.size(); ++i)
        drawAgentPanel(s, i, l.under[i]);
}

}  // namespace proreff::app
