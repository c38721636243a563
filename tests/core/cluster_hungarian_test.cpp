// The Hungarian algorithm against brute force.
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <numeric>
#include <set>
#include <stdexcept>

#include "core/cluster/hungarian.h"
#include "core/util/rng.h"

using namespace proreff;

namespace {

/// Minimum cost over all injective maps of the smaller side into the larger.
double bruteForce(const Eigen::MatrixXd& c) {
    const bool wide = c.rows() <= c.cols();
    const Eigen::MatrixXd m = wide ? c : Eigen::MatrixXd(c.transpose());
    std::vector<int> cols(static_cast<size_t>(m.cols()));
    std::iota(cols.begin(), cols.end(), 0);
    double best = std::numeric_limits<double>::infinity();
    do {  // every permutation; the first rows() entries give the map
        double total = 0;
        for (Eigen::Index i = 0; i < m.rows(); ++i) total += m(i, cols[i]);
        best = std::min(best, total);
    } while (std::next_permutation(cols.begin(), cols.end()));
    return best;
}

Eigen::MatrixXd randomMatrix(Rng& rng, int r, int c, bool integers) {
    Eigen::MatrixXd m(r, c);
    for (int i = 0; i < r; ++i)
        for (int j = 0; j < c; ++j)
            m(i, j) = integers ? rng.uniformInt(-3, 5) : rng.uniform(-1.0, 4.0);
    return m;
}

void expectValid(const Assignment& a, const Eigen::MatrixXd& c) {
    ASSERT_EQ(a.rowToCol.size(), static_cast<size_t>(c.rows()));
    std::set<int> used;
    double total = 0;
    int matched = 0;
    for (size_t i = 0; i < a.rowToCol.size(); ++i) {
        const int j = a.rowToCol[i];
        if (j < 0) continue;
        ASSERT_LT(j, c.cols());
        EXPECT_TRUE(used.insert(j).second) << "column " << j << " used twice";
        total += c(static_cast<Eigen::Index>(i), j);
        ++matched;
    }
    EXPECT_EQ(matched, std::min(c.rows(), c.cols()));
    EXPECT_NEAR(total, a.cost, 1e-12);
}

}  // namespace

TEST(ClusterHungarian, MatchesBruteForceOnRandomSquareMatrices) {
    Rng rng(2024);
    for (int trial = 0; trial < 200; ++trial) {
        const Eigen::MatrixXd c = randomMatrix(rng, 6, 6, trial % 2 == 1);  // odd: many ties
        const Assignment a = hungarian(c);
        expectValid(a, c);
        ASSERT_NEAR(a.cost, bruteForce(c), 1e-9) << "trial " << trial << "\n" << c;
    }
}

TEST(ClusterHungarian, MatchesBruteForceOnRectangularMatrices) {
    Rng rng(7);
    for (int trial = 0; trial < 100; ++trial) {
        const int r = 1 + trial % 6, c = 1 + (trial / 6) % 6;
        const Eigen::MatrixXd m = randomMatrix(rng, r, c, false);
        const Assignment a = hungarian(m);
        expectValid(a, m);
        ASSERT_NEAR(a.cost, bruteForce(m), 1e-9) << r << " x " << c << "\n" << m;
        const long unmatched = std::count(a.rowToCol.begin(), a.rowToCol.end(), -1);
        EXPECT_EQ(unmatched, std::max(0, r - c));
    }
}

TEST(ClusterHungarian, KnownCasesAndErrors) {
    Eigen::MatrixXd c(3, 3);
    c << 4, 1, 3, 2, 0, 5, 3, 2, 2;
    const Assignment a = hungarian(c);
    EXPECT_EQ(a.rowToCol, (std::vector<int>{1, 0, 2}));
    EXPECT_DOUBLE_EQ(a.cost, 5.0);
    EXPECT_TRUE(hungarian(Eigen::MatrixXd(0, 0)).rowToCol.empty());
    EXPECT_EQ(hungarian(Eigen::MatrixXd(2, 0)).rowToCol, (std::vector<int>{-1, -1}));
    c(1, 1) = std::numeric_limits<double>::quiet_NaN();
    EXPECT_THROW(hungarian(c), std::invalid_argument);
}
