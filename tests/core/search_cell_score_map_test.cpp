// The whole-cloud cell scores of the studio's "cells" heatmap: every cell of the map of a whole
// cloud scored by the ProReFF planner at each level, and the scores mapped onto the points.
#include <gtest/gtest.h>

#include <cmath>

#include "core/errors.h"
#include "core/io/float16.h"
#include "core/search/cell_points.h"
#include "core/search/cell_score_map.h"
#include "core/search/floor_grounds.h"
#include "core/search/proreff_planner.h"
#include "core/util/rng.h"

namespace proreff {
namespace {

constexpr int kDim = 16;

AgentParams smallParams() {
    AgentParams p;
    p.clusters = 3;
    p.sphereOffsets = 120;
    p.radii = {0.1, 1.0};
    p.voxel = 0;
    p.seed = 5;
    return p;
}

struct Cloud {
    std::vector<float> positions;
    std::vector<float> rows;
    void push(const Eigen::Vector3f& p, const float* e) {
        positions.insert(positions.end(), {p.x(), p.y(), p.z()});
        rows.insert(rows.end(), e, e + kDim);
    }
    size_t size() const { return positions.size() / 3; }
    std::vector<uint16_t> halves() const {
        std::vector<uint16_t> h(rows.size());
        floatsToHalves(rows.data(), h.data(), rows.size());
        return h;
    }
};

Eigen::Vector3f around(Rng& rng, const Eigen::Vector3f& centre) {
    return centre + Eigen::Vector3f(float(rng.uniform(-1.2, 1.2)), float(rng.uniform(-1.2, 1.2)),
                                    float(rng.uniform(-0.5, 0.5)));
}

Eigen::VectorXf randomUnit(Rng& rng) {
    Eigen::VectorXf v(kDim);
    for (int k = 0; k < kDim; ++k) v[k] = float(rng.normal(0, 1));
    return v.normalized();
}

/// Cell (0, 0): the field's own predictions for q at the finest radius; cell (1, 0): random
/// directions; cell (2, 0): too few points to score (clusters - 1).
class CellScoreMapTest : public ::testing::Test {
  protected:
    void SetUp() override {
        q_ = randomUnit(rng_);
        Eigen::MatrixXf mu;
        Eigen::VectorXf var;
        field_.predict(q_.data(), fibonacciSphere(200, params_.radii[0]), mu, var);
        for (Eigen::Index i = 0; i < mu.cols(); ++i)
            cloud_.push(around(rng_, {1.5f, 1.5f, 1.f}), mu.col(i).data());
        for (int i = 0; i < 200; ++i)
            cloud_.push(around(rng_, {4.5f, 1.5f, 1.f}), randomUnit(rng_).data());
        for (int i = 0; i < params_.clusters - 1; ++i)
            cloud_.push(around(rng_, {7.5f, 1.5f, 1.f}), randomUnit(rng_).data());
        halves_ = cloud_.halves();
    }
    CellScoreMap makeMap() const {
        return CellScoreMap(cloud_.positions.data(), halves_.data(), cloud_.size(), kDim, {0.0},
                            params_);
    }
    /// The map cell with the key of a position.
    static int cellAt(const SemanticMap& map, const Eigen::Vector3f& p) {
        const Eigen::Vector3i key = map.cellKey(p);
        for (size_t c = 0; c < map.cells().size(); ++c)
            if (map.cells()[c].key == key) return int(c);
        return -1;
    }

    Rng rng_{11};
    AgentParams params_ = smallParams();
    FieldModel field_{kDim, 3};
    Eigen::VectorXf q_;
    Cloud cloud_;
    std::vector<uint16_t> halves_;
};

TEST_F(CellScoreMapTest, ScoresExactlyTheCellsWithAtLeastKPoints) {
    CellScoreMap m = makeMap();
    const CellLevelScores s = m.score(field_, q_);
    ASSERT_EQ(s.cells.size(), 3u);
    ASSERT_EQ(s.radii, params_.radii);
    int scored = 0;
    for (const CellScore& c : s.cells) {
        ASSERT_EQ(c.score.size(), 2u);
        for (double d : c.score) EXPECT_EQ(std::isfinite(d), c.points >= params_.clusters);
        scored += c.points >= params_.clusters;
        EXPECT_FALSE(c.visited);
    }
    EXPECT_EQ(scored, 2);
    EXPECT_EQ(s.scored, 2);
    for (size_t l = 0; l < 2; ++l) {
        EXPECT_LE(s.lo[l], s.hi[l]);
        for (const CellScore& c : s.cells)
            if (std::isfinite(c.score[l])) {
                EXPECT_GE(c.score[l], s.lo[l] - 1e-6);
                EXPECT_LE(c.score[l], s.hi[l] + 1e-6);
            }
    }
}

TEST_F(CellScoreMapTest, EveryPointCarriesItsCellsScore) {
    CellScoreMap m = makeMap();
    const CellLevelScores s = m.score(field_, q_);
    ASSERT_EQ(s.points.size(), 2u);
    ASSERT_EQ(m.size(), cloud_.size());
    int nan = 0;
    for (size_t i = 0; i < cloud_.size(); ++i) {
        const Eigen::Vector3f p(cloud_.positions.data() + 3 * i);
        const int c = cellAt(m.map(), p);
        ASSERT_GE(c, 0);
        EXPECT_EQ(m.owners()[i], c);
        for (size_t l = 0; l < 2; ++l) {
            const double want = s.cells[size_t(c)].score[l];
            ASSERT_EQ(s.points[l].size(), cloud_.size());
            if (std::isnan(want)) {
                EXPECT_TRUE(std::isnan(s.points[l][i]));
                nan += l == 0;
            } else {
                EXPECT_FLOAT_EQ(s.points[l][i], float(want));
            }
        }
    }
    EXPECT_EQ(nan, params_.clusters - 1);
}

TEST_F(CellScoreMapTest, TheFieldsOwnPredictionsScoreLowerAndLevelsDiffer) {
    CellScoreMap m = makeMap();
    const CellLevelScores s = m.score(field_, q_);
    const int match = cellAt(m.map(), {1.5f, 1.5f, 1.f}),
              other = cellAt(m.map(), {4.5f, 1.5f, 1.f});
    ASSERT_GE(match, 0);
    ASSERT_GE(other, 0);
    const auto& a = s.cells[size_t(match)].score;
    const auto& b = s.cells[size_t(other)].score;
    EXPECT_LT(a[0], b[0]);
    EXPECT_LT(a[0], 0.5 * b[0]);
    EXPECT_GT(std::abs(a[0] - a[1]), 1e-4) << "the two radii gave the same score";
}

TEST_F(CellScoreMapTest, CellsAreClusteredOnceAcrossQueries) {
    CellScoreMap m = makeMap();
    const CellLevelScores first = m.score(field_, q_);
    EXPECT_EQ(first.reclustered, 2);
    const Eigen::VectorXf other = randomUnit(rng_);
    const CellLevelScores second = m.score(field_, other);
    EXPECT_EQ(second.reclustered, 0);
    EXPECT_NE(first.cells[0].score[0], second.cells[0].score[0]);
    // The same query again gives the same scores.
    const CellLevelScores again = m.score(field_, q_);
    for (size_t c = 0; c < first.cells.size(); ++c)
        for (size_t l = 0; l < 2; ++l)
            if (std::isfinite(first.cells[c].score[l])) {
                EXPECT_DOUBLE_EQ(again.cells[c].score[l], first.cells[c].score[l]);
            }
}

TEST_F(CellScoreMapTest, AFieldOfAnotherWidthIsAUsageError) {
    CellScoreMap m = makeMap();
    EXPECT_THROW(m.score(FieldModel(8, 1), q_), UsageError);
    EXPECT_THROW(m.score(field_, Eigen::VectorXf::Ones(kDim + 1)), UsageError);
}

TEST(CellsOfPoints, SquareAroundTheCentreAndNearestInHeight) {
    const std::vector<Eigen::Vector3f> centres{
        {1.5f, 1.5f, 1.25f}, {1.5f, 1.5f, 4.25f}, {4.5f, 1.5f, 1.25f}};
    const std::vector<Eigen::Vector3f> points{
        {0.2f, 2.9f, 0.5f}, {0.2f, 2.9f, 3.5f}, {4.f, 0.1f, 9.f}, {-0.1f, 1.f, 1.f}, {20, 1, 1}};
    EXPECT_EQ(cellsOfPoints(centres, points, 3.0), (std::vector<int>{0, 1, 2, -1, -1}));
    EXPECT_EQ(cellsOfPoints({}, points, 3.0), std::vector<int>(5, -1));
    // A point on the border of two squares goes to the lower index.
    EXPECT_EQ(cellsOfPoints(centres, {{3.f, 1.f, 1.25f}}, 3.0), std::vector<int>{0});

    std::vector<CellScore> cells(3);
    cells[0].score = {0.5, NAN};
    cells[2].score = {0.25, 0.75};
    const auto s = pointCellScores(cells, {0, 1, 2, -1}, 2);
    ASSERT_EQ(s.size(), 2u);
    EXPECT_FLOAT_EQ(s[0][0], 0.5f);
    EXPECT_TRUE(std::isnan(s[1][0]));
    EXPECT_TRUE(std::isnan(s[0][1]));
    EXPECT_FLOAT_EQ(s[1][2], 0.75f);
    EXPECT_TRUE(std::isnan(s[0][3]));
    EXPECT_EQ(scoreLevels(cells), 2u);
}

TEST(FloorGrounds, MedianCameraHeightMinusTheCameraMadeAscending) {
    // Floor 0: cameras at 1.5, 1.6, 9 (median 1.6); floor 2: one camera at 1.0 (below floor 0).
    const auto g = floorGrounds({1.5, 9.0, 1.6, 1.0}, {0, 0, 0, 2}, 1.5);
    ASSERT_EQ(g.size(), 3u);
    EXPECT_NEAR(g[0], 0.1, 1e-12);
    EXPECT_NEAR(g[1], 0.1, 1e-12);  // no viewpoint: the floor below's
    EXPECT_NEAR(g[2], 0.1, 1e-12);  // never below the floor under it
    EXPECT_EQ(floorGrounds({}, {}, 1.5), std::vector<double>{0.0});
}

}  // namespace
}  // namespace proreff
