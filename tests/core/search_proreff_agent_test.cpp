// The ProReFF agent end to end on a hand-made building with a random-weight field: episodes run
// to the end with a sane record, exploit a visible look-alike, and repeat exactly.
#include <gtest/gtest.h>

#include <set>

#include "core/errors.h"
#include "core/field/field_io.h"
#include "core/search/agent_factory.h"
#include "core/search/proreff_agent.h"
#include "core/search/search_world.h"
#include "core/search/simulator.h"
#include "search_test_world.h"

using namespace proreff;
using namespace proreff::test;

namespace {

SearchWorldOptions dinoOnly() {
    SearchWorldOptions o;
    o.encoders = {"synth-dino"};
    return o;
}

/// A line v0 .. v5 (2 m apart), a kettle beside v5; every viewpoint sees a dozen unrelated points
/// 1.8 m to its side (never visited; v0's all in one cell), and v2 sees a kettle-like point
/// (similarity 0.4: above tau, below tau_stop) at v5.
class ProreffAgentTest : public ::testing::Test {
  protected:
    void SetUp() override {
        world_ = std::make_unique<SearchTestWorld>(dir_.path() / "data");
        for (int i = 0; i < 6; ++i) world_->addViewpoint(2.0 * i, 0);
        for (int i = 0; i < 5; ++i) world_->link(i, i + 1);
        world_->addObject("kettle", {10.4, 0, 0.9});
        for (int i = 0; i < 6; ++i)
            for (int k = 0; k < 12; ++k)
                world_->addPoint(i, {float(2 * i) + 0.09f * float(k), 1.8f, 0.5f + 0.1f * k},
                                 0.05f);
        world_->addPoint(2, {10.3f, 0.f, 0.9f}, 0.4f);
        world_->write();
        FieldModel field(768, 11);
        model_ = dir_.path() / "field.safetensors";
        saveField(model_, field, nullptr, {});
        params_.model = model_.string();
    }
    TempDir dir_;
    std::unique_ptr<SearchTestWorld> world_;
    std::filesystem::path model_;
    AgentParams params_;
};

TEST_F(ProreffAgentTest, RunsAnEpisodeToTheEndWithASaneRecord) {
    const SearchWorld world(world_->root(), "mini", dinoOnly());
    const Challenge challenge = world_->challenge("v0", {"v5"});
    auto agent = createAgent("proreff", params_);
    EXPECT_EQ(agent->name(), "proreff");
    const Episode e = runEpisode(world, challenge, *agent);
    EXPECT_TRUE(e.success);
    EXPECT_EQ(e.path.front(), "v0");
    EXPECT_EQ(e.path.back(), "v5");
    ASSERT_FALSE(e.decisions.empty());
    EXPECT_LE(e.steps, 5);
    const std::set<std::string> modes{"exploit", "explore", "fallback"};
    bool exploited = false;
    for (const StepRecord& s : e.decisions) {
        EXPECT_TRUE(modes.count(s.info.mode)) << s.info.mode;
        EXPECT_GT(s.info.milliseconds, 0.0);
        EXPECT_FALSE(s.info.cells.empty());
        if (s.info.mode == "exploit") {
            exploited = true;
            EXPECT_GT(s.info.bestSimilarity, params_.tau);
            EXPECT_EQ(s.to, "v5");  // the unvisited viewpoint nearest to the kettle-like point
        } else {
            ASSERT_EQ(s.info.levelCosts.size(), 2u);
            ASSERT_EQ(s.info.runningBest.size(), 2u);
        }
    }
    EXPECT_TRUE(exploited);

    auto again = createAgent("proreff", params_);
    const Episode repeat = runEpisode(world, challenge, *again);
    EXPECT_EQ(repeat.path, e.path);
    ASSERT_EQ(repeat.decisions.size(), e.decisions.size());
    for (size_t i = 0; i < e.decisions.size(); ++i) {
        EXPECT_EQ(repeat.decisions[i].info.mode, e.decisions[i].info.mode);
        EXPECT_EQ(repeat.decisions[i].info.levelCosts, e.decisions[i].info.levelCosts);
    }
}

TEST_F(ProreffAgentTest, ExploresWithoutAnythingSimilarAndRecordsCellScores) {
    const SearchWorld world(world_->root(), "mini", dinoOnly());
    Challenge challenge = world_->challenge("v0", {"v5"});
    challenge.target = "towel";  // nothing in the map resembles it
    auto agent = createAgent("proreff", params_);
    EpisodeOptions options;
    options.maxSteps = 3;
    const Episode e = runEpisode(world, challenge, *agent, options);
    ASSERT_FALSE(e.decisions.empty());
    const DecisionInfo& first = e.decisions.front().info;
    EXPECT_NE(first.mode, "exploit");
    EXPECT_LT(first.bestSimilarity, params_.tau);
    ASSERT_GE(first.chosenCell, 0);
    ASSERT_LT(first.chosenCell, int(first.cells.size()));
    EXPECT_EQ(first.cells[size_t(first.chosenCell)].score.size(), 2u);
    EXPECT_FALSE(first.cells[size_t(first.chosenCell)].visited);
    EXPECT_EQ(first.runningBest, first.levelCosts);
    EXPECT_FALSE(std::isnan(first.goalPoint.x()));
}

TEST_F(ProreffAgentTest, BadModelsAreNamed) {
    AgentParams p = params_;
    p.model.clear();
    EXPECT_THROW(createProreffAgent(p), UsageError);
    p.model = (dir_.path() / "missing.safetensors").string();
    try {
        createProreffAgent(p);
        FAIL() << "no error for a missing model";
    } catch (const DataError& e) {
        EXPECT_NE(std::string(e.what()).find("missing.safetensors"), std::string::npos);
    }
    // A field of another width than the world's dino cloud (768) is refused when the episode
    // starts, naming the file (the agent is made before it knows the world).
    FieldModel narrow(512, 1);
    p.model = (dir_.path() / "clip.safetensors").string();
    saveField(p.model, narrow, nullptr, {});
    const auto agent = createProreffAgent(p);
    const SearchWorld world(world_->root(), "mini", dinoOnly());
    EpisodeOptions one;
    one.maxSteps = 1;
    try {
        runEpisode(world, world_->challenge("v0", {"v5"}), *agent, one);
        FAIL() << "no error for a field of another width";
    } catch (const DataError& e) {
        EXPECT_NE(std::string(e.what()).find("clip.safetensors"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("512"), std::string::npos) << e.what();
    }
}

}  // namespace

TEST_F(ProreffAgentTest, ControlsChangeOnlyWhatTheLevelsAreMadeOf) {
    const SearchWorld world(world_->root(), "mini", dinoOnly());
    EpisodeOptions one;
    one.maxSteps = 1;
    const auto firstCosts = [&](const std::string& agentName, const AgentParams& p,
                                const std::string& target) {
        Challenge c = world_->challenge("v0", {"v5"});
        c.target = target;  // nothing in the map passes tau for these
        auto agent = createAgent(agentName, p);
        const Episode e = runEpisode(world, c, *agent, one);
        EXPECT_FALSE(e.decisions.empty());
        EXPECT_NE(e.decisions.front().info.mode, "exploit") << agentName;
        return e.decisions.front().info.levelCosts;
    };
    // The method: the field's predictions depend on the query.
    EXPECT_NE(firstCosts("proreff", params_, "towel"), firstCosts("proreff", params_, "cup"));
    // Query-blind: the same predictions whatever the target, so the same costs.
    EXPECT_EQ(firstCosts("proreff-blind", params_, "towel"),
              firstCosts("proreff-blind", params_, "cup"));
    // No field: no model needed, every level the query itself, so the levels cost the same.
    AgentParams noModel = params_;
    noModel.model.clear();
    EXPECT_EQ(createAgent("proreff-nofield", noModel)->name(), "proreff-nofield");
    EXPECT_THROW(createAgent("proreff-blind", noModel), UsageError);
    const std::vector<double> towel = firstCosts("proreff-nofield", noModel, "towel");
    ASSERT_EQ(towel.size(), 2u);
    EXPECT_DOUBLE_EQ(towel[0], towel[1]);
    EXPECT_NE(towel, firstCosts("proreff-nofield", noModel, "cup"));

    const Eigen::VectorXf q = Eigen::VectorXf::Unit(768, 3);
    const ClusterSummary s = queryOnlySummary(q, 10);
    ASSERT_EQ(s.centroids.rows(), 10);
    EXPECT_TRUE(s.centroids.row(7).transpose().isApprox(q));
    EXPECT_EQ(s.sigma.sum(), 0.f);
    EXPECT_EQ(s.sizes, std::vector<int>(10, 1));
}
