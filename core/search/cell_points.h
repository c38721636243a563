#pragma once
// Cell scores on cloud points (GL-free): which logged cell holds a point, and each point's cell
// score per context level. Shared by the agent-path figure, the studio's whole-cloud cell
// heatmap and its agents mode (scores of a logged ProReFF decision).
#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "core/search/agent.h"

namespace proreff {

/// For each of n points (positions: 3n floats), the index into `centres` of the cell holding it:
/// the cell whose cellSize square (around its centre, in x and y) holds the point and whose centre
/// is nearest in height (the lowest index on ties); -1 when no cell does
/// (always for a non-finite position).
std::vector<int> cellsOfPoints(const std::vector<Eigen::Vector3f>& centres, const float* positions,
                               size_t n, double cellSize);

/// The same for points given as vectors.
std::vector<int> cellsOfPoints(const std::vector<Eigen::Vector3f>& centres,
                               const std::vector<Eigen::Vector3f>& points, double cellSize);

/// The centres of logged cells.
std::vector<Eigen::Vector3f> cellCentres(const std::vector<CellScore>& cells);

/// out[l][i] = cells[owner[i]].score[l], for l below `levels`; NaN where owner[i] is -1, the cell
/// has no score at level l, or the score is not finite.
std::vector<std::vector<float>> pointCellScores(const std::vector<CellScore>& cells,
                                                const std::vector<int>& owner, size_t levels);

/// The most levels any cell holds a score for.
size_t scoreLevels(const std::vector<CellScore>& cells);

}  // namespace proreff
