#pragma once
// The ProReFF Wasserstein score of every cell of a whole scan at every context level, for one
// target query (GL-free; the studio's "cells" heatmap).
//
// A cell is a cell of the agent's SemanticMap (semantic_map.h) built from every point of the
// cloud at once, nothing visited: a cellSize square column of one storey (floors from the
// viewpoints' floor grounds, floor_grounds.h), its points merged per voxel. A level is one
// context radius r_l of params.radii: the field's predictions f(q, v) on a sphere of radius r_l,
// summarised by K-means (PredictionCache). A cell's score at level l is the ProReFF planner's
// D_l(c) = angularWasserstein(P_l, C_c) (proreff_planner.h, computed by ProreffPlanner itself);
// low D = the cell looks like the context the field predicts around the target. Cells with
// fewer than K = params.clusters map points are not scored (NaN).
#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/field/field_model.h"
#include "core/search/agent.h"
#include "core/search/agent_params.h"
#include "core/search/proreff_planner.h"
#include "core/search/semantic_map.h"

namespace proreff {

struct CellLevelScores {
    std::vector<double> radii;  ///< the levels' radii (params.radii)
    /// Every map cell (map order): centre, map points, score[l] = D_l (NaN when not scored);
    /// visited is false.
    std::vector<CellScore> cells;
    /// points[l][i]: the score at level l of the cell holding input point i (cell_points.h's
    /// mapping); NaN when that cell is not scored.
    std::vector<std::vector<float>> points;
    /// Per level: the smallest and largest finite cell score (NaN when no cell is scored).
    std::vector<float> lo, hi;
    int scored = 0;       ///< cells with a score
    int reclustered = 0;  ///< cells K-means summarised by this call (0 once cached)
    double milliseconds = 0;
};

/// The cells scored at `level`, lowest D (most promising) first; ties keep map order. Empty for
/// a level out of range.
std::vector<int> cellsByScore(const CellLevelScores& scores, int level);

class CellScoreMap {
  public:
    /// Builds the map of n points (positions: 3n floats; embeddings: n x dim float16 rows) with
    /// params' voxel, cellSize and floorSlack over the given floor grounds (ascending; empty:
    /// cube cells). Throws UsageError as SemanticMap does (bad option, non-finite position, zero
    /// embedding, naming the row).
    CellScoreMap(const float* positions, const uint16_t* embeddings, size_t n, int dim,
                 std::vector<double> floorHeights, AgentParams params = {});

    /// Scores every cell for the target query q (dim values) with `field`. The cells are K-means
    /// summarised on the first call only; later queries or fields reuse them. Throws UsageError
    /// when the field's or q's width is not dim, or params are out of range (planner's rules).
    CellLevelScores score(const FieldModel& field, const Eigen::VectorXf& q);

    const SemanticMap& map() const { return map_; }
    const AgentParams& params() const { return params_; }
    /// Input points.
    size_t size() const { return owner_.size(); }
    /// The map cell holding each input point (-1: none).
    const std::vector<int>& owners() const { return owner_; }

  private:
    AgentParams params_;
    SemanticMap map_;
    ProreffPlanner planner_;
    PredictionCache predictions_;
    std::vector<int> owner_;
};

}  // namespace proreff
