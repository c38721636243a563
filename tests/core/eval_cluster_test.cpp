// Protocol (b) on a synthetic scene: a perfect prediction has D = 0, the mean baseline's
// degenerate clustering is handled and equals its closed form, a predictor that knows the local
// embedding beats the random and mean baselines, and everything is seeded.
#include <gtest/gtest.h>

#include "tests/common/scratch_dir.h"

#include "core/cluster/angular_wasserstein.h"
#include "core/cluster/cluster_summary.h"
#include "core/errors.h"
#include "core/eval/cluster_eval.h"
#include "core/eval/eval_scene.h"
#include "core/eval/neighbour_field.h"
#include "eval_test_util.h"

using namespace proreff;
using namespace proreff::test;

namespace {

constexpr int kDim = 8;

class ClusterEvalTest : public ScratchDirTest {
  protected:
    void SetUp() override {
        ScratchDirTest::SetUp();
        std::mt19937 rng(5);
        writeCloud(dir_ / "scene", kDim, 2,
                   twoRegionScene(kDim, 120, 480, axis(kDim, 0), axis(kDim, 1), rng));
        scene_ = {"scene", std::make_shared<const StoredFeatureCloud>(dir_ / "scene")};
    }
    EvalScene scene_;
};

double angle(const Eigen::VectorXf& a, const Eigen::VectorXf& b) {
    return std::acos(std::clamp(double(a.normalized().dot(b.normalized())), -1.0, 1.0));
}

}  // namespace

TEST_F(ClusterEvalTest, PerfectPredictionsGiveZeroAndTheMeanBaselineItsClosedForm) {
    const StoredFeatureCloud& cloud = *scene_.cloud;
    std::vector<size_t> idx;
    for (size_t i = 0; i < 200; ++i) idx.push_back(i * 3);
    const Eigen::MatrixXf gt = embeddingsOf(cloud, idx);
    KMeansOptions o;
    o.k = 10;
    o.seed = 9;
    const ClusterSummary gtSummary = summarize(gt.data(), size_t(gt.cols()), kDim, o);
    EXPECT_DOUBLE_EQ(clusterDistance(gt, gtSummary, 10, 9, 1), 0.0);

    // All predictions identical (fewer distinct directions than K): K equal centroids, sigma 0.
    const Eigen::VectorXf m = axis(kDim, 3);
    const Eigen::MatrixXf same = m.replicate(1, 200);
    o.seed = 9;
    const ClusterSummary degenerate = summarize(same.data(), 200, kDim, o);
    ASSERT_EQ(degenerate.centroids.rows(), 10);
    for (int j = 0; j < 10; ++j) {
        EXPECT_LT((degenerate.centroids.row(j).transpose() - m).norm(), 1e-6f);
        EXPECT_EQ(degenerate.sigma(j), 0.f);
    }
    double expected = 0;
    for (int j = 0; j < 10; ++j)
        expected += angle(m, gtSummary.centroids.row(j).transpose()) + gtSummary.sigma(j);
    EXPECT_NEAR(clusterDistance(same, gtSummary, 10, 9, 1), expected / 10, 1e-4);
}

TEST_F(ClusterEvalTest, AFieldThatKnowsTheLocalEmbeddingBeatsRandomAndMean) {
    // Queries come from region A (exactly the 20% unlike the scene mean); a constant field
    // predicting A's direction is right there, the random draws come mostly from B, the train mean
    // is B's.
    FieldModel base = constantField(axis(kDim, 0));
    FieldModel aligned = constantField(axis(kDim, 1));
    AlignModel align = constantAlign(kDim, Eigen::Vector3f(0.f, 0.f, 0.5f));
    FieldPredictor predictor(&base, &aligned, &align, 1);
    ClusterEvalOptions o;
    o.protocol = EvalProtocol::Building;
    o.queries = 6;
    o.k = 4;
    o.radius = 1.5f;
    o.seed = 2;
    o.threads = 1;
    const std::vector<EvalConfig> configs = allEvalConfigs();
    // The ceiling looks the scene itself up: it should know the neighbourhood best of all.
    const NeighbourField lookup({scene_.cloud}, NeighbourFieldOptions{});
    const auto run = [&] {
        return clusterEval({scene_}, predictor, axis(kDim, 1), configs, o, {}, &lookup);
    };
    const ClusterEvalResult r = run();
    EXPECT_EQ(r.drawn, 6u);
    ASSERT_EQ(r.queries.size() + r.skippedFewGt, 6u);
    ASSERT_GE(r.queries.size(), 4u);
    for (const ClusterQuery& q : r.queries) {
        EXPECT_LT(q.point, 120u) << "query not from the dissimilar region";
        EXPECT_GE(q.gtCount, 4u);
        EXPECT_LT(q.distance.at(EvalConfig::Base), q.distance.at(EvalConfig::Random));
        EXPECT_LT(q.distance.at(EvalConfig::Base), q.distance.at(EvalConfig::SceneSample));
        // Random directions in R^E are nearly orthogonal to everything.
        EXPECT_GT(q.distance.at(EvalConfig::Random), q.distance.at(EvalConfig::SceneSample));
        EXPECT_LT(q.distance.at(EvalConfig::Base), q.distance.at(EvalConfig::TrainMean));
        EXPECT_LT(q.distance.at(EvalConfig::Base), q.distance.at(EvalConfig::Mean));
        // The aligned field predicts B's direction everywhere: as bad as the train-mean baseline
        // (B's) with or without the oracle's q', on the sphere or not; base predicts A
        // everywhere, so base-sphere equals base.
        EXPECT_NEAR(q.distance.at(EvalConfig::Aligned), q.distance.at(EvalConfig::TrainMean), 1e-3);
        EXPECT_NEAR(q.distance.at(EvalConfig::AlignedSphere), q.distance.at(EvalConfig::TrainMean),
                    1e-3);
        EXPECT_NEAR(q.distance.at(EvalConfig::AlignedShuffled),
                    q.distance.at(EvalConfig::TrainMean), 1e-3);
        EXPECT_NEAR(q.distance.at(EvalConfig::BaseSphere), q.distance.at(EvalConfig::Base), 1e-3);
        EXPECT_LT(q.distance.at(EvalConfig::Empirical), q.distance.at(EvalConfig::SceneSample));
        EXPECT_LT(q.distance.at(EvalConfig::Empirical), q.distance.at(EvalConfig::Mean));
        EXPECT_GT(q.empiricalCovered, 0u);
        for (EvalConfig c : configs)
            EXPECT_NEAR(q.centroidTerm.at(c) + q.spreadTerm.at(c), q.distance.at(c), 1e-9);
        EXPECT_EQ(q.viewpoint, -1);
    }
    // Seeded: the same seed gives the same queries and distances, another seed other queries.
    const ClusterEvalResult again = run();
    ASSERT_EQ(again.queries.size(), r.queries.size());
    for (size_t i = 0; i < r.queries.size(); ++i) {
        EXPECT_EQ(again.queries[i].point, r.queries[i].point);
        EXPECT_EQ(again.queries[i].distance, r.queries[i].distance);
    }
    o.seed = 3;
    const ClusterEvalResult other = run();
    bool differs = other.queries.size() != r.queries.size();
    for (size_t i = 0; !differs && i < r.queries.size(); ++i)
        differs = other.queries[i].point != r.queries[i].point;
    EXPECT_TRUE(differs);
}

TEST_F(ClusterEvalTest, SkipsQueriesWithTooFewGtPointsAndRejectsMissingModels) {
    FieldModel base = constantField(axis(kDim, 0));
    FieldPredictor predictor(&base, nullptr, nullptr, 1);
    ClusterEvalOptions o;
    o.protocol = EvalProtocol::Building;
    o.queries = 5;
    o.k = 10;
    o.radius = 0.01f;  // almost nobody has 10 neighbours this close
    o.threads = 1;
    const ClusterEvalResult r =
        clusterEval({scene_}, predictor, {}, {EvalConfig::Base, EvalConfig::Random}, o);
    EXPECT_EQ(r.drawn, 5u);
    EXPECT_EQ(r.skippedFewGt, 5u);
    EXPECT_TRUE(r.queries.empty());
    EXPECT_THROW(clusterEval({scene_}, predictor, {}, {EvalConfig::Aligned}, o), UsageError);
    EXPECT_THROW(clusterEval({scene_}, predictor, {}, {EvalConfig::TrainMean}, o), UsageError);
    EXPECT_THROW(clusterEval({scene_}, predictor, {},
                             {EvalConfig::BaseSphere, EvalConfig::AlignedShuffled}, o),
                 UsageError);
    FieldModel wide = constantField(axis(kDim + 2, 0));
    FieldPredictor other(&wide, nullptr, nullptr, 1);
    EXPECT_THROW(clusterEval({scene_}, other, {}, {EvalConfig::Base}, o), DataError);
}

TEST_F(ClusterEvalTest, ViewpointProtocolKeepsQueriesGtAndMeanInsideOneViewpoint) {
    // Viewpoint 0 at the origin: 30 points of direction 0 among 120 of direction 2; viewpoint 1
    // at x = 10: 30 of direction 3 among 120 of direction 1. The scene mean is per viewpoint, so
    // the candidates are exactly each viewpoint's 30 odd points.
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> u(-1.f, 1.f);
    std::vector<SyntheticPoint> pts;
    for (int vp = 0; vp < 2; ++vp)
        for (int i = 0; i < 150; ++i) {
            const bool odd = i < 30;
            const int dir = vp == 0 ? (odd ? 0 : 2) : (odd ? 3 : 1);
            pts.push_back({Eigen::Vector3f(10.f * vp + u(rng), u(rng), 0.3f * u(rng)),
                           noisy(axis(kDim, dir), 0.05f, rng), vp});
        }
    writeCloud(dir_ / "vp", kDim, 2, pts);
    const EvalScene scene{"vp", std::make_shared<const StoredFeatureCloud>(dir_ / "vp")};
    FieldModel base = constantField(axis(kDim, 2));
    FieldPredictor predictor(&base, nullptr, nullptr, 1);
    ClusterEvalOptions o;
    o.k = 3;
    o.radius = 4.f;
    o.queries = 2;
    o.threads = 1;
    const std::vector<EvalConfig> configs{EvalConfig::Base, EvalConfig::Mean,
                                          EvalConfig::SceneSample};
    const ClusterEvalResult r = clusterEval({scene}, predictor, {}, configs, o);
    EXPECT_EQ(r.scenes, 2u);
    EXPECT_EQ(r.availableScenes, 2u);
    ASSERT_EQ(r.queries.size(), 4u);
    for (const ClusterQuery& q : r.queries) {
        ASSERT_TRUE(q.viewpoint == 0 || q.viewpoint == 1);
        EXPECT_EQ(pts[q.point].viewpoint, q.viewpoint);
        EXPECT_LT(q.point % 150, 30u) << "query not among its viewpoint's dissimilar points";
        EXPECT_EQ(q.gtCount, 150u);  // the viewpoint's points only (all within 4 m)
    }
    // Viewpoint 0's mean is mostly direction 2, what the constant field predicts: base is as
    // good as the GT-scene mean there, and far worse on viewpoint 1.
    EXPECT_NEAR(r.queries[0].distance.at(EvalConfig::Base),
                r.queries[0].distance.at(EvalConfig::Mean), 0.15);
    EXPECT_GT(r.queries[2].distance.at(EvalConfig::Base),
              r.queries[2].distance.at(EvalConfig::Mean) + 0.5);

    // A sample of one scene evaluates that scene exactly as the full run does.
    o.scenes = 1;
    const ClusterEvalResult one = clusterEval({scene}, predictor, {}, configs, o);
    EXPECT_EQ(one.scenes, 1u);
    EXPECT_EQ(one.availableScenes, 2u);
    ASSERT_EQ(one.queries.size(), 2u);
    const size_t offset = one.queries[0].viewpoint == 0 ? 0 : 2;
    for (size_t i = 0; i < 2; ++i) {
        EXPECT_EQ(one.queries[i].point, r.queries[offset + i].point);
        EXPECT_EQ(one.queries[i].distance, r.queries[offset + i].distance);
    }
}
