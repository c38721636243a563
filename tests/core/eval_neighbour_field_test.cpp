// The ceiling of D (core/eval/neighbour_field.h) on train clouds whose answer is known: the
// points most like the query stand in for it, each reads its own observation at the offset,
// the prediction is their normalised mean, an uncovered offset gets the covered mean, the pool
// is a seeded sample, and clusterEval scores the configuration "empirical" with it.
#include <gtest/gtest.h>

#include "tests/common/scratch_dir.h"

#include "core/errors.h"
#include "core/eval/cluster_eval.h"
#include "core/eval/neighbour_field.h"
#include "eval_test_util.h"

using namespace proreff;
using namespace proreff::test;

namespace {

constexpr int kDim = 8;

/// Viewpoint v: an object point of embedding `object` at (10 v, 0, 0), a point of embedding
/// `right[v]` one metre to its +x, and a floor point of axis 7 below it.
std::vector<SyntheticPoint> trainPoints(const Eigen::VectorXf& object,
                                        const std::vector<Eigen::VectorXf>& right) {
    std::vector<SyntheticPoint> points;
    for (int v = 0; v < int(right.size()); ++v) {
        const Eigen::Vector3f at(10.f * float(v), 0.f, 0.f);
        points.push_back({at, object, v});
        points.push_back({at + Eigen::Vector3f(1.f, 0.f, 0.f), right[size_t(v)], v});
        points.push_back({at + Eigen::Vector3f(0.f, 0.f, -1.f), axis(kDim, 7), v});
    }
    return points;
}

class NeighbourFieldTest : public ScratchDirTest {
  protected:
    std::shared_ptr<const StoredFeatureCloud> cloud(const std::string& name,
                                                    const std::vector<SyntheticPoint>& points,
                                                    int viewpoints) {
        writeCloud(dir_ / name, kDim, viewpoints, points);
        return std::make_shared<const StoredFeatureCloud>(dir_ / name);
    }
};

}  // namespace

TEST_F(NeighbourFieldTest, EachNeighbourReadsItsOwnObservationAtTheOffset) {
    // Two viewpoints hold the object; to its right one sees axis 1, the other axis 2. A third
    // viewpoint's point 1 m to the right of a *different* object (axis 3) must not count.
    std::vector<SyntheticPoint> points = trainPoints(axis(kDim, 0), {axis(kDim, 1), axis(kDim, 2)});
    points.push_back({{50.f, 0.f, 0.f}, axis(kDim, 3), 2});
    points.push_back({{51.f, 0.f, 0.f}, axis(kDim, 4), 2});
    NeighbourFieldOptions o;
    o.neighbours = 2;
    o.pool = 0;
    const NeighbourField field({cloud("train", points, 3)}, o);
    EXPECT_EQ(field.poolSize(), points.size());

    Eigen::Matrix3Xf offsets(3, 3);
    offsets.col(0) << 1.f, 0.f, 0.f;      // the right-hand points
    offsets.col(1) << 1.1f, 0.1f, 0.05f;  // within the tolerance of them
    offsets.col(2) << 0.f, 0.f, 5.f;      // nothing there
    const NeighbourPrediction p = field.predict(2.f * axis(kDim, 0), offsets);
    const Eigen::VectorXf expected = (axis(kDim, 1) + axis(kDim, 2)).normalized();
    EXPECT_EQ(p.covered, 2u);
    EXPECT_LT((p.mu.col(0) - expected).norm(), 1e-3f);
    EXPECT_LT((p.mu.col(1) - expected).norm(), 1e-3f);
    // The uncovered offset: the mean of everything the neighbours covered for this query.
    EXPECT_LT((p.mu.col(2) - expected).norm(), 1e-3f);

    // Downward the floor is found; the query like axis 3 reads its own viewpoint's axis 4.
    Eigen::Matrix3Xf down(3, 1);
    down << 0.f, 0.f, -1.f;
    EXPECT_LT((field.predict(axis(kDim, 0), down).mu.col(0) - axis(kDim, 7)).norm(), 1e-3f);
    NeighbourFieldOptions one = o;
    one.neighbours = 1;
    const NeighbourField single({cloud("train1", points, 3)}, one);
    EXPECT_LT((single.predict(axis(kDim, 3), offsets.leftCols(1)).mu.col(0) - axis(kDim, 4)).norm(),
              1e-3f);
}

TEST_F(NeighbourFieldTest, TheToleranceDecidesWhatCounts) {
    const std::vector<SyntheticPoint> points = trainPoints(axis(kDim, 0), {axis(kDim, 1)});
    Eigen::Matrix3Xf offsets(3, 1);
    offsets << 1.4f, 0.f, 0.f;  // 0.4 m from the right-hand point
    NeighbourFieldOptions o;
    o.neighbours = 1;
    const auto c = cloud("train", points, 1);
    EXPECT_EQ(NeighbourField({c}, o).predict(axis(kDim, 0), offsets).covered, 0u);
    o.tolerance = 0.5f;
    const NeighbourPrediction p = NeighbourField({c}, o).predict(axis(kDim, 0), offsets);
    EXPECT_EQ(p.covered, 1u);
    EXPECT_LT((p.mu.col(0) - axis(kDim, 1)).norm(), 1e-3f);
}

TEST_F(NeighbourFieldTest, NothingCoveredFallsBackToTheNeighboursOwnEmbeddings) {
    const std::vector<SyntheticPoint> points = trainPoints(axis(kDim, 0), {axis(kDim, 1)});
    NeighbourFieldOptions o;
    o.neighbours = 1;
    const NeighbourField field({cloud("train", points, 1)}, o);
    Eigen::Matrix3Xf far(3, 2);
    far << 0.f, 3.f, 0.f, 3.f, 9.f, 0.f;
    const NeighbourPrediction p = field.predict(axis(kDim, 0), far);
    EXPECT_EQ(p.covered, 0u);
    for (int j = 0; j < 2; ++j) EXPECT_LT((p.mu.col(j) - axis(kDim, 0)).norm(), 1e-3f);
}

TEST_F(NeighbourFieldTest, ThePoolIsASeededSampleAndNeighboursComeMostAlikeFirst) {
    std::mt19937 rng(3);
    std::vector<SyntheticPoint> points;
    for (int i = 0; i < 200; ++i)
        points.push_back({{float(i), 0.f, 0.f}, noisy(axis(kDim, i % kDim), 0.3f, rng), 0});
    const auto c = cloud("train", points, 1);
    NeighbourFieldOptions o;
    o.pool = 50;
    o.neighbours = 5;
    const NeighbourField a({c}, o), b({c}, o);
    EXPECT_EQ(a.poolSize(), 50u);
    const Eigen::VectorXf q = axis(kDim, 2);
    const std::vector<size_t> na = a.nearest(q);
    EXPECT_EQ(na, b.nearest(q));
    ASSERT_EQ(na.size(), 5u);
    o.seed = 99;
    EXPECT_NE(NeighbourField({c}, o).nearest(q), na);  // another draw of the pool
    o.pool = 0;
    o.neighbours = 5;
    const NeighbourField all({c}, o);
    EXPECT_EQ(all.poolSize(), 200u);
    const std::vector<size_t> best = all.nearest(q);
    // Most alike first: every returned point's cosine is at least the next one's, and none left
    // out beats the last.
    std::vector<float> cos;
    for (size_t i = 0; i < points.size(); ++i) cos.push_back(points[i].embedding.dot(q));
    for (size_t k = 1; k < best.size(); ++k) EXPECT_GE(cos[best[k - 1]] + 1e-3f, cos[best[k]]);
    for (size_t i = 0; i < points.size(); ++i) {
        if (std::find(best.begin(), best.end(), i) == best.end()) {
            EXPECT_LE(cos[i], cos[best.back()] + 1e-3f);
        }
    }
}

TEST_F(NeighbourFieldTest, RefusesWhatCannotWork) {
    const auto c = cloud("train", trainPoints(axis(kDim, 0), {axis(kDim, 1)}), 1);
    NeighbourFieldOptions o;
    EXPECT_THROW(NeighbourField({}, o), std::invalid_argument);
    o.neighbours = 0;
    EXPECT_THROW(NeighbourField({c}, o), std::invalid_argument);
    o.neighbours = 1;
    o.tolerance = 0.f;
    EXPECT_THROW(NeighbourField({c}, o), std::invalid_argument);
    o.tolerance = 0.25f;
    const NeighbourField field({c}, o);
    EXPECT_THROW(field.predict(Eigen::VectorXf::Ones(kDim + 1), Eigen::Matrix3Xf::Zero(3, 1)),
                 std::invalid_argument);
    writeCloud(dir_ / "wide", kDim + 2, 1, {{{0.f, 0.f, 0.f}, axis(kDim + 2, 0), 0}});
    EXPECT_THROW(NeighbourField({c, std::make_shared<const StoredFeatureCloud>(dir_ / "wide")}, o),
                 std::invalid_argument);
}

TEST_F(NeighbourFieldTest, ClusterEvalScoresTheCeilingAndNeedsItsField) {
    // The val scene repeats the train structure: around each object point (axis 0) lie points of
    // axis 1 at +x. The looked-up field predicts them; a random prediction does not.
    std::vector<Eigen::VectorXf> rights(6, axis(kDim, 1));
    const std::vector<SyntheticPoint> train = trainPoints(axis(kDim, 0), rights);
    std::vector<SyntheticPoint> val;
    std::mt19937 rng(8);
    for (int i = 0; i < 60; ++i) {
        const float x = 0.05f * float(i);
        val.push_back({{x, 0.f, 0.f}, noisy(axis(kDim, 1), 0.05f, rng), 0});
    }
    val.push_back({{-1.f, 0.f, 0.f}, axis(kDim, 0), 0});
    const EvalScene scene{"val", cloud("val", val, 1)};
    const NeighbourField field({cloud("train", train, 6)}, NeighbourFieldOptions{});
    FieldModel base = constantField(axis(kDim, 5));
    FieldPredictor predictor(&base, nullptr, nullptr, 1);
    ClusterEvalOptions o;
    o.protocol = EvalProtocol::Building;
    o.queries = 1;
    o.k = 2;
    o.radius = 3.f;
    o.candidateFraction = 0.01;  // the one point unlike the scene mean: the object
    const std::vector<EvalConfig> configs{EvalConfig::Empirical, EvalConfig::Random};
    EXPECT_THROW(clusterEval({scene}, predictor, {}, configs, o), UsageError);
    const ClusterEvalResult r = clusterEval({scene}, predictor, {}, configs, o, {}, &field);
    ASSERT_EQ(r.queries.size(), 1u);
    const ClusterQuery& q = r.queries.front();
    EXPECT_EQ(q.point, val.size() - 1);
    EXPECT_GT(q.empiricalCovered, 0u);
    EXPECT_LT(q.empiricalCovered, q.gtCount);
    EXPECT_LT(q.distance.at(EvalConfig::Empirical), 0.6 * q.distance.at(EvalConfig::Random));
}
