// The agents mode's colouring: each agent's observed cloud by the similarity to the target, or,
// in the cells colouring, a ProReFF agent's cell scores (Wasserstein D of its latest scored
// decision up to the timeline, at the selected level) mapped onto the points like the path
// figure does (core/search/cell_points.h). Low D is drawn bright; unscored cells grey.
#include <fmt/core.h>

#include <cmath>

#include "app/studio/agents_mode.h"
#include "app/studio/studio.h"
#include "core/search/cell_points.h"
#include "core/search/episode_replay.h"

namespace proreff::app {

const StepRecord* AgentsMode::cellDecision(const Studio& s, size_t i) const {
    if (s.state().color != ColorMode::Cells || i >= tracks_.size()) return nullptr;
    return lastScoredDecision(tracks_[i].episode(), timeline_);
}

void AgentsMode::uploadColors(Studio& s, size_t i) {
    AgentTrack& t = tracks_[i];
    PointRenderer& r = s.view().points(kFirstSlot + i);
    const StepRecord* d = cellDecision(s, i);
    const size_t level = size_t(std::max(0, s.state().level));
    const std::string key =
        d ? fmt::format("cells {} {}", d->step, level) : std::string("similarity");
    if (key == t.uploadedColor) {
        if (!d) r.setRange(s.state().rangeLo, s.state().rangeHi);
        return;
    }
    t.uploadedColor = key;
    const std::vector<Eigen::Vector3f>& positions = s.data().positions;
    if (!d) {
        if (similarity_.size() == positions.size()) r.setScalars(similarity_);
        r.setRange(s.state().rangeLo, s.state().rangeHi);
        return;
    }
    const std::vector<CellScore>& cells = d->info.cells;
    const std::vector<int> owner =
        cellsOfPoints(cellCentres(cells), positions, s.cellParams().cellSize);
    const auto scores = pointCellScores(cells, owner, level + 1);
    float lo = INFINITY, hi = -INFINITY;
    for (const CellScore& c : cells)
        if (level < c.score.size() && std::isfinite(c.score[level])) {
            lo = std::min(lo, float(c.score[level]));
            hi = std::max(hi, float(c.score[level]));
        }
    r.setScalars(scores[level]);
    if (lo <= hi) {
        r.setRange(hi > lo ? hi : lo + 1e-3f, lo);  // reversed: the lowest D bright
    } else {
        r.setColoring(PointColoring::Uniform);  // nothing scored at this level
    }
}

}  // namespace proreff::app
