#pragma once
// The Hungarian algorithm (Kuhn-Munkres with row potentials and shortest augmenting paths,
// O(r^2 c) for r <= c): a minimum-cost assignment for a rectangular cost matrix.
#include <Eigen/Core>
#include <vector>

namespace proreff {

struct Assignment {
    /// For each row, its column; -1 for the rows left unmatched when rows > cols.
    std::vector<int> rowToCol;
    /// Sum of the matched costs.
    double cost = 0.0;
};

/// Matches min(rows, cols) pairs, each row and column at most once, minimising the total cost.
/// An empty matrix gives an empty assignment. Throws std::invalid_argument on a non-finite cost.
Assignment hungarian(const Eigen::MatrixXd& cost);

}  // namespace proreff
