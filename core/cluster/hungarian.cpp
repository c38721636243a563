#include "core/cluster/hungarian.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace proreff {
namespace {

/// r <= c. Returns for each row its column.
std::vector<int> solveWide(const Eigen::MatrixXd& a) {
    const int r = static_cast<int>(a.rows()), c = static_cast<int>(a.cols());
    const double inf = std::numeric_limits<double>::infinity();
    // 1-based: column 0 is a virtual column holding the row being inserted.
    std::vector<double> u(r + 1, 0.0), v(c + 1, 0.0);
    std::vector<int> colRow(c + 1, 0), way(c + 1, 0);
    for (int row = 1; row <= r; ++row) {
        colRow[0] = row;
        int col0 = 0;
        std::vector<double> minv(c + 1, inf);
        std::vector<char> used(c + 1, 0);
        do {
            used[col0] = 1;
            const int i0 = colRow[col0];
            double delta = inf;
            int col1 = 0;
            for (int j = 1; j <= c; ++j) {
                if (used[j]) continue;
                const double reduced = a(i0 - 1, j - 1) - u[i0] - v[j];
                if (reduced < minv[j]) {
                    minv[j] = reduced;
                    way[j] = col0;
                }
                if (minv[j] < delta) {
                    delta = minv[j];
                    col1 = j;
                }
            }
            for (int j = 0; j <= c; ++j) {
                if (used[j]) {
                    u[colRow[j]] += delta;
                    v[j] -= delta;
                } else {
                    minv[j] -= delta;
                }
            }
            col0 = col1;
        } while (colRow[col0] != 0);
        do {  // flip the augmenting path
            const int col1 = way[col0];
            colRow[col0] = colRow[col1];
            col0 = col1;
        } while (col0 != 0);
    }
    std::vector<int> rowToCol(r, -1);
    for (int j = 1; j <= c; ++j)
        if (colRow[j] != 0) rowToCol[colRow[j] - 1] = j - 1;
    return rowToCol;
}

}  // namespace

Assignment hungarian(const Eigen::MatrixXd& cost) {
    if (!cost.allFinite()) throw std::invalid_argument("hungarian: the cost matrix is not finite");
    Assignment out;
    if (cost.rows() == 0 || cost.cols() == 0) {
        out.rowToCol.assign(static_cast<size_t>(cost.rows()), -1);
        return out;
    }
    if (cost.rows() <= cost.cols()) {
        out.rowToCol = solveWide(cost);
    } else {
        const std::vector<int> colToRow = solveWide(cost.transpose());
        out.rowToCol.assign(static_cast<size_t>(cost.rows()), -1);
        for (size_t j = 0; j < colToRow.size(); ++j)
            out.rowToCol[colToRow[j]] = static_cast<int>(j);
    }
    for (size_t i = 0; i < out.rowToCol.size(); ++i)
        if (out.rowToCol[i] >= 0) out.cost += cost(static_cast<Eigen::Index>(i), out.rowToCol[i]);
    return out;
}

}  // namespace proreff
