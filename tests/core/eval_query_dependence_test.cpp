// Query dependence (core/eval/query_dependence.h) on a hand-made scene: three categories, each an
// object with its own look and its own surroundings; probes, pairwise cosines, retrieval ranks
// and cluster shares for an oracle, a query-blind and an echoing predictor.
#include <gtest/gtest.h>

#include "core/errors.h"
#include "core/eval/eval_report.h"
#include "core/eval/query_dependence.h"
#include "eval_test_util.h"
#include "world_test_util.h"

using namespace proreff;
using namespace proreff::test;
namespace fs = std::filesystem;

namespace {

constexpr int kDim = 8;
const std::vector<std::string> kCategories{"kettle", "towel", "pillow"};

/// Object c: a 0.4 m cube at x = 10 c with embedding axis(c); its surroundings (0.5 m from the
/// box) axis(3 + c); far background axis(7).
class QueryDependenceTest : public ::testing::Test {
  protected:
    void SetUp() override {
        std::mt19937 rng(1);
        std::vector<SyntheticPoint> points;
        for (int c = 0; c < 3; ++c) {
            const Eigen::Vector3f centre(10.f * c, 0.f, 1.f);
            for (int i = 0; i < 40; ++i) {
                const Eigen::Vector3f d = Eigen::Vector3f::Random() * 0.19f;
                points.push_back({centre + d, noisy(axis(kDim, c), 0.05f, rng), 0});
            }
            for (int i = 0; i < 60; ++i) {
                Eigen::Vector3f dir = Eigen::Vector3f::Random();
                dir.z() = 0;
                dir.normalize();
                points.push_back({centre + dir * 0.75f, noisy(axis(kDim, 3 + c), 0.05f, rng), 0});
            }
            points.push_back({centre + Eigen::Vector3f(4.f, 0, 0), axis(kDim, 7), 0});
        }
        writeCloud(dir_.path() / "cloud", kDim, 1, points);
        scenes_.push_back({"s", std::make_shared<const StoredFeatureCloud>(dir_.path() / "cloud")});
        House h;
        for (int c = 0; c < 3; ++c) {
            HouseCategory cat;
            cat.index = c;
            cat.name = kCategories[size_t(c)];
            h.categories.push_back(cat);
            HouseObject o;
            o.index = c;
            o.category = c;
            o.center = Eigen::Vector3d(10.0 * c, 0, 1);
            o.radii = Eigen::Vector3d::Constant(0.2);
            h.objects.push_back(o);
        }
        houses_.push_back(h);
        for (int c = 0; c < 3; ++c) texts_[kCategories[size_t(c)]] = axis(kDim, c);
    }

    std::vector<CategoryProbe> probes(std::vector<std::string>* leftOut = nullptr) const {
        QueryDependenceOptions o;
        o.offsets = 32;
        o.k = 3;
        return categoryProbes(scenes_, houses_, kCategories, texts_, o, leftOut);
    }

    TempDir dir_;
    std::vector<EvalScene> scenes_;
    std::vector<House> houses_;
    std::map<std::string, Eigen::VectorXf> texts_;
};

}  // namespace

TEST_F(QueryDependenceTest, ProbesSeparateTheObjectFromItsSurroundings) {
    const auto p = probes();
    ASSERT_EQ(p.size(), 3u);
    for (int c = 0; c < 3; ++c) {
        const CategoryProbe& pc = p[size_t(c)];
        EXPECT_EQ(pc.category, kCategories[size_t(c)]);
        EXPECT_EQ(pc.objects, 1u);
        EXPECT_EQ(pc.objectPoints, 40u);
        EXPECT_EQ(pc.neighbourhoodPoints, 60u);  // the background 4 m away is not in it
        EXPECT_GT(pc.image.dot(axis(kDim, c)), 0.99f);
        EXPECT_GT(pc.neighbourhood.dot(axis(kDim, 3 + c)), 0.99f);
        EXPECT_EQ(pc.neighbourhoodSample.cols(), 32);
    }
}

TEST_F(QueryDependenceTest, CategoriesWithoutObjectsAreLeftOutAndNamed) {
    texts_["remote"] = axis(kDim, 6);
    std::vector<std::string> cats = kCategories;
    cats.push_back("remote");
    std::vector<std::string> leftOut;
    QueryDependenceOptions o;
    const auto p = categoryProbes(scenes_, houses_, cats, texts_, o, &leftOut);
    EXPECT_EQ(p.size(), 3u);
    EXPECT_EQ(leftOut, std::vector<std::string>{"remote"});
    texts_.erase("remote");
    EXPECT_THROW(categoryProbes(scenes_, houses_, cats, texts_, o), UsageError);
}

TEST_F(QueryDependenceTest, OracleRetrievesBlindDoesNotEchoTiesLose) {
    QueryDependenceOptions o;
    o.offsets = 32;
    o.k = 3;
    // The oracle predicts, for the query axis(c) (text) or ~axis(c) (image), the surroundings
    // axis(3 + c); the blind predictor always the first category's surroundings.
    const SpherePredictor oracle = [](const Eigen::VectorXf& q, const Eigen::Matrix3Xf& v) {
        Eigen::Index c;
        q.head(3).maxCoeff(&c);
        return Eigen::MatrixXf(axis(kDim, int(3 + c)).replicate(1, v.cols()));
    };
    const SpherePredictor blind = [](const Eigen::VectorXf&, const Eigen::Matrix3Xf& v) {
        return Eigen::MatrixXf(axis(kDim, 3).replicate(1, v.cols()));
    };
    const QueryDependenceResult r = queryDependence(
        probes(), {{"oracle", oracle}, {"blind", blind}, {"query", echoPredictor()}}, o);
    ASSERT_EQ(r.rows.size(), 6u);
    EXPECT_NEAR(r.chance(), 1.0 / 3.0, 1e-12);
    EXPECT_NEAR(r.textPairwiseCosine, 0.0, 1e-6);
    EXPECT_NEAR(r.neighbourhoodPairwiseCosine, 0.0, 0.02);
    const auto row = [&](const std::string& c, const std::string& q) {
        for (const auto& x : r.rows)
            if (x.config == c && x.query == q) return x;
        ADD_FAILURE() << c << " " << q;
        return QueryDependenceRow{};
    };
    for (const char* q : {"text", "image"}) {
        EXPECT_DOUBLE_EQ(row("oracle", q).retrieval.top1, 1.0) << q;
        EXPECT_DOUBLE_EQ(row("oracle", q).retrieval.meanRank, 1.0) << q;
        EXPECT_NEAR(row("oracle", q).pairwiseCosine, 0.0, 1e-6) << q;
        EXPECT_NEAR(row("oracle", q).largestClusterShare, 1.0 / 3.0, 1e-9) << q;
        // Blind: the same prediction for all, right for one category only; all in one cluster.
        EXPECT_NEAR(row("blind", q).retrieval.top1, 1.0 / 3.0, 1e-12) << q;
        EXPECT_NEAR(row("blind", q).pairwiseCosine, 1.0, 1e-6) << q;
        EXPECT_NEAR(row("blind", q).largestClusterShare, 1.0, 1e-9) << q;
        EXPECT_DOUBLE_EQ(row("blind", q).retrieval.top5, 1.0) << q;  // only 3 candidates
    }
    // The raw query is (up to the noise) orthogonal to every neighbourhood: no better than
    // chance, and its means are the queries.
    EXPECT_LT(row("query", "text").retrieval.top1, 1.0);
    EXPECT_NEAR(row("query", "text").pairwiseCosine, r.textPairwiseCosine, 1e-6);

    // The report carries it through JSON and Markdown.
    EvalReport report;
    report.queryDependence = r;
    report.queryDependenceOptions = o;
    const EvalReport back = parseEvalReport(evalReportJson(report), "test");
    ASSERT_TRUE(back.queryDependence.has_value());
    ASSERT_EQ(back.queryDependence->rows.size(), 6u);
    EXPECT_EQ(back.queryDependence->probes.size(), 3u);
    EXPECT_EQ(back.queryDependence->probes[1].category, "towel");
    EXPECT_EQ(back.queryDependence->probes[1].neighbourhoodPoints, 60u);
    EXPECT_DOUBLE_EQ(back.queryDependence->rows[1].retrieval.top1, r.rows[1].retrieval.top1);
    EXPECT_EQ(back.queryDependenceOptions.offsets, 32);
    const std::string md = evalReportMarkdown(report);
    EXPECT_NE(md.find("Query dependence"), std::string::npos) << md;
    EXPECT_NE(md.find("| oracle | text | 0.000 | 100.0% |"), std::string::npos) << md;
}

TEST(QueryDependence, RetrievalRankCountsTiesAgainstTheTarget) {
    Eigen::MatrixXf candidates(2, 3);
    candidates << 1, 0, 1, 0, 1, 0;  // columns: e0, e1, e0
    const Eigen::Vector2f p(1, 0);
    EXPECT_EQ(retrievalRank(p, candidates, 0), 2);  // tied with column 2
    EXPECT_EQ(retrievalRank(p, candidates, 1), 3);
    EXPECT_EQ(retrievalRank(Eigen::Vector2f(0, 1), candidates, 1), 1);
}

TEST_F(QueryDependenceTest, TooFewProbesAreRefused) {
    auto p = probes();
    p.resize(1);
    EXPECT_THROW(queryDependence(p, {{"query", echoPredictor()}}, QueryDependenceOptions{}),
                 UsageError);
}

// The ceiling "empirical": a probe's category is looked up by its text or image query, the
// table's level nearest to the radius gives centroids in proportion to their cluster sizes, an
// unmeasured category echoes its query, and a query of no probe is refused.
TEST(QueryDependence, TheEmpiricalPredictorFollowsTheTable) {
    CeilingTable table;
    table.radii = {0.1, 1.0};
    table.dim = 3;
    table.clusters = 2;
    ClusterSummary near, far;
    near.centroids = Eigen::MatrixXf::Identity(2, 3);
    near.sigma = Eigen::VectorXf::Zero(2);
    near.sizes = {1, 1};
    far.centroids.resize(2, 3);
    far.centroids << 0, 0, 1, 0, 1, 0;
    far.sigma = Eigen::VectorXf::Zero(2);
    far.sizes = {3, 1};
    table.levels["kettle"] = {near, far};
    std::vector<CategoryProbe> probes(2);
    probes[0].category = "kettle";
    probes[0].text = Eigen::Vector3f(1, 0, 0);
    probes[0].image = Eigen::Vector3f(0.6f, 0.8f, 0);
    probes[1].category = "towel";
    probes[1].text = Eigen::Vector3f(0, 1, 0);
    probes[1].image = Eigen::Vector3f(0, 0.6f, 0.8f);
    const SpherePredictor predict = empiricalPredictor(table, probes, 0.9f);
    const Eigen::Matrix3Xf offsets = Eigen::Matrix3Xf::Zero(3, 8);
    for (const Eigen::VectorXf& q : {probes[0].text, probes[0].image}) {
        const Eigen::MatrixXf mu = predict(q, offsets);
        ASSERT_EQ(mu.cols(), 8);
        int first = 0;
        for (Eigen::Index t = 0; t < 8; ++t) first += mu(2, t) == 1.0f;
        EXPECT_EQ(first, 6);  // sizes 3 : 1 of the 1 m level
    }
    const Eigen::MatrixXf echo = predict(probes[1].text, offsets);
    EXPECT_TRUE(echo.col(5).isApprox(probes[1].text));
    EXPECT_THROW(predict(Eigen::Vector3f(0, 0, 1), offsets), UsageError);
}
