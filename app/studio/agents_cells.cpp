// The agents mode's colourings: each agent's observed cloud by the similarity to the target, or,
// in the cells colouring, a ProReFF agent's cell scores (Wasserstein D of its latest scored
// decision up to the timeline, at the selected level) mapped onto the points like the path
// figure does (core/search/cell_points.h). Low D is drawn bright; unscored cells grey.
#include <fmt/core.h>

#include <cmath>

#include "app/studio/agents_mode.h"
#include "app/studio/cells_coloring.h"
#include "app/studio/studio.h"
#include "core/search/cell_points.h"
#include "core/search/episode_replay.h"

namespace proreff::app {

namespace {

class AgentsColoring : public Coloring {
  public:
    AgentsColoring(AgentsMode& mode, const char* name) : mode_(mode), name_(name) {}
    const char* name() const override { return name_; }
    int views(const Studio&) const override { return std::max<int>(1, int(mode_.tracks().size())); }
    PointQuantity* quantity(Studio& s, int view) override {
        return mode_.trackQuantity(s, size_t(view));
    }

  private:
    AgentsMode& mode_;
    const char* name_;
};

class AgentsSimilarityColoring : public AgentsColoring {
  public:
    explicit AgentsSimilarityColoring(AgentsMode& mode) : AgentsColoring(mode, "similarity") {}
    std::string caption() const override { return "cosine similarity"; }
    std::string caption2() const override { return "(to the target)"; }
};

class AgentsCellsColoring : public AgentsColoring {
  public:
    explicit AgentsCellsColoring(AgentsMode& mode) : AgentsColoring(mode, "cells") {}
    std::string caption() const override { return "Wasserstein D"; }
    std::string caption2() const override { return "(low = promising)"; }
};

}  // namespace

AgentsMode::AgentsMode()
    : similarityColoring_(std::make_unique<AgentsSimilarityColoring>(*this)),
      cellsColoring_(std::make_unique<AgentsCellsColoring>(*this)) {}

std::vector<Coloring*> AgentsMode::colorings() const {
    return {similarityColoring_.get(), cellsColoring_.get()};
}

const StepRecord* AgentsMode::cellDecision(const Studio& s, size_t i) const {
    if (s.coloring() != cellsColoring_.get() || i >= session_.runs().size()) return nullptr;
    return lastScoredDecision(session_.runs()[i].episode(), session_.timeline());
}

PointQuantity* AgentsMode::trackQuantity(Studio& s, size_t i) {
    syncViews();
    if (i >= views_.size()) return nullptr;
    AgentView& v = views_[i];
    const std::vector<float>& similarity = session_.similarity();
    if (v.similarity.scalars().size() != similarity.size()) v.similarity.setScalars(similarity);
    PointQuantity* q = &v.similarity;
    if (const StepRecord* d = cellDecision(s, i)) {
        fillCells(s, v, *d);
        if (v.cells.hasValues()) q = &v.cells;
    }
    q->prepare(v.mask, v.maskKey);
    return q;
}

void AgentsMode::fillCells(Studio& s, AgentView& v, const StepRecord& d) {
    const size_t level = size_t(std::max(0, s.state().level));
    const std::string key = fmt::format("{} {}", d.step, level);
    if (key == v.cellsShown) return;
    v.cellsShown = key;
    const std::vector<CellScore>& cells = d.info.cells;
    const std::vector<int> owner =
        cellsOfPoints(cellCentres(cells), s.data().positions, cellParams().cellSize);
    auto scores = pointCellScores(cells, owner, level + 1);
    bool scored = false;
    for (const CellScore& c : cells)
        scored |= level < c.score.size() && std::isfinite(c.score[level]);
    v.cells.setReversed(true);  // the lowest D (the most promising cell) bright
    if (scored)
        v.cells.setScalars(std::move(scores[level]));
    else
        v.cells.clear();  // nothing scored at this level: the similarity
}

}  // namespace proreff::app
