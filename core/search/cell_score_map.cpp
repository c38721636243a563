#include "core/search/cell_score_map.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>

#include "core/errors.h"
#include "core/search/cell_points.h"
#include "core/search/map_options.h"

namespace proreff {

CellScoreMap::CellScoreMap(const float* positions, const uint16_t* embeddings, size_t n, int dim,
                           std::vector<double> floorHeights, AgentParams params)
    : params_(std::move(params)),
      map_(dim, semanticMapOptions(params_, std::move(floorHeights))),
      planner_(params_) {
    if (n > 0) map_.add(positions, embeddings, n);
    std::vector<Eigen::Vector3f> centres;
    for (const MapCell& c : map_.cells()) centres.push_back(c.center);
    owner_ = cellsOfPoints(centres, positions, n, params_.cellSize);
}

CellLevelScores CellScoreMap::score(const FieldModel& field, const Eigen::VectorXf& q) {
    const auto t0 = std::chrono::steady_clock::now();
    if (field.embeddingDim() != map_.dim())
        throw UsageError("cell scores: the field's embeddings have " +
                         std::to_string(field.embeddingDim()) + " values, the cloud's " +
                         std::to_string(map_.dim()));
    planner_.setLevels(predictions_.levels(field, q, params_));
    // The map has no query, so the planner never exploits: it scores every unvisited cell.
    const PlanResult plan = planner_.plan(map_, Eigen::Vector3f::Zero());
    const size_t L = params_.radii.size();
    constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
    CellLevelScores out;
    out.radii = params_.radii;
    out.cells = plan.info.cells;
    out.lo.assign(L, kNaN);
    out.hi.assign(L, kNaN);
    for (CellScore& c : out.cells) {
        if (!c.score.empty()) ++out.scored;
        c.score.resize(L, std::numeric_limits<double>::quiet_NaN());
        for (size_t l = 0; l < L; ++l) {
            if (!std::isfinite(c.score[l])) continue;
            const float s = float(c.score[l]);
            out.lo[l] = std::isnan(out.lo[l]) ? s : std::min(out.lo[l], s);
            out.hi[l] = std::isnan(out.hi[l]) ? s : std::max(out.hi[l], s);
        }
    }
    out.points = pointCellScores(out.cells, owner_, L);
    out.reclustered = planner_.lastReclustered();
    out.milliseconds =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    return out;
}

std::vector<int> cellsByScore(const CellLevelScores& scores, int level) {
    std::vector<int> order;
    if (level < 0) return order;
    const size_t l = size_t(level);
    for (size_t c = 0; c < scores.cells.size(); ++c) {
        const auto& d = scores.cells[c].score;
        if (l < d.size() && std::isfinite(d[l])) order.push_back(int(c));
    }
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
        return scores.cells[size_t(a)].score[l] < scores.cells[size_t(b)].score[l];
    });
    return order;
}

}  // namespace proreff
