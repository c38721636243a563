// The cells colouring's UI: in the colour panel the field choice and the level selector; beside
// it a sortable table of the best scored cells.
#include <fmt/core.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "app/studio/cells_coloring.h"
#include "app/studio/panels.h"
#include "app/studio/studio.h"

namespace proreff::app {

namespace {

constexpr int kMaxRows = 50;

/// Sort key of a cell for a table column: 0 rank, 1 centre (unsorted), 2 points, 3.. D per level
/// (unscored last).
double cellKey(const CellScore& c, int column, int index) {
    if (column == 2) return c.points;
    if (column >= 3) {
        const size_t l = size_t(column - 3);
        return l < c.score.size() && std::isfinite(c.score[l]) ? c.score[l] : INFINITY;
    }
    return index;
}

/// The table; a click on a row flies the camera to that cell.
void cellTable(Studio& s, CellsColoring& cells, const CellLevelScores& scores, int level) {
    std::vector<int> order = cellsByScore(scores, level);
    if (order.size() > size_t(kMaxRows)) order.resize(size_t(kMaxRows));
    ImGui::Text("best %zu of %d scored cells (of %zu)", order.size(), scores.scored,
                scores.cells.size());
    const int columns = 3 + int(scores.radii.size());
    const ImGuiTableFlags flags = ImGuiTableFlags_Sortable | ImGuiTableFlags_RowBg |
                                  ImGuiTableFlags_Borders | ImGuiTableFlags_ScrollY |
                                  ImGuiTableFlags_ScrollX | ImGuiTableFlags_SizingFixedFit;
    if (!ImGui::BeginTable("best cells", columns, flags, ImVec2(0, 130))) return;
    ImGui::TableSetupScrollFreeze(1, 1);  // the header and the rank stay in view
    ImGui::TableSetupColumn("#", ImGuiTableColumnFlags_DefaultSort);
    ImGui::TableSetupColumn("centre", ImGuiTableColumnFlags_NoSort);
    ImGui::TableSetupColumn("points");
    for (double r : scores.radii) ImGui::TableSetupColumn(fmt::format("D {:.1f} m", r).c_str());
    ImGui::TableHeadersRow();
    std::vector<int> rank(scores.cells.size(), 0);
    for (size_t i = 0; i < order.size(); ++i) rank[size_t(order[i])] = int(i) + 1;
    if (const ImGuiTableSortSpecs* specs = ImGui::TableGetSortSpecs(); specs && specs->SpecsCount) {
        const int column = specs->Specs[0].ColumnIndex;
        const bool up = specs->Specs[0].SortDirection == ImGuiSortDirection_Ascending;
        auto key = [&](int c) {
            return column == 0 ? double(rank[size_t(c)])
                               : cellKey(scores.cells[size_t(c)], column, c);
        };
        std::stable_sort(order.begin(), order.end(),
                         [&](int a, int b) { return up ? key(a) < key(b) : key(a) > key(b); });
    }
    for (int c : order) {
        const CellScore& cell = scores.cells[size_t(c)];
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        if (ImGui::Selectable(fmt::format("{}##cell{}", rank[size_t(c)], c).c_str(), false,
                              ImGuiSelectableFlags_SpanAllColumns))
            act(s, [&] { cells.flyTo(s, rank[size_t(c)]); });
        ImGui::TableNextColumn();
        ImGui::Text("%.1f %.1f %.1f", cell.center.x(), cell.center.y(), cell.center.z());
        ImGui::TableNextColumn();
        ImGui::Text("%d", cell.points);
        for (double d : cell.score) {
            ImGui::TableNextColumn();
            if (std::isfinite(d)) {
                ImGui::Text("%.3f", d);
            } else {
                ImGui::TextDisabled("-");
            }
        }
    }
    ImGui::EndTable();
}

}  // namespace

void drawLevelSelector(Studio& s) {
    const auto& radii = cellParams().radii;
    ImGui::TextUnformatted("level");
    for (size_t l = 0; l < radii.size(); ++l) {
        ImGui::SameLine();
        if (ImGui::RadioButton(fmt::format("r = {:.1f} m", radii[l]).c_str(),
                               s.state().level == int(l)))
            act(s, [&] { setCellLevel(s, int(l)); });
    }
}

void drawCellControls(Studio& s, CellsColoring& cells) {
    if (s.fields().size() > 1) {
        const int current = cells.field(s);
        if (ImGui::BeginCombo("cell field", s.fields()[size_t(current)].label.c_str())) {
            for (size_t f = 0; f < s.fields().size(); ++f)
                if (ImGui::Selectable(s.fields()[f].label.c_str(), int(f) == current))
                    act(s, [&] { cells.setField(s, int(f)); });
            ImGui::EndCombo();
        }
    }
    drawLevelSelector(s);
    if (s.fields().empty()) {
        ImGui::TextDisabled("cells: no field loaded (--model)");
    } else if (!cells.scores()) {
        ImGui::TextDisabled("cells: type a query to score them");
    }
}

void drawCellTable(Studio& s, CellsColoring& cells, const Rect& slot) {
    const CellLevelScores* scores = cells.scores();
    if (!scores) return;
    beginDocked("Best cells", slot);
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyle().Colors[ImGuiCol_TextDisabled]);
    ImGui::TextWrapped("Wasserstein D, low = promising; click: fly there");
    ImGui::PopStyleColor();
    cellTable(s, cells, *scores, s.state().level);
    ImGui::End();
}

}  // namespace proreff::app
