// The ceilings (core/search/shell_samples.h, ceiling_table.h, proreff-empirical / proreff-gt):
// shell pairs are taken within one observation, at the level's distance from points inside the
// category's boxes; the table round-trips and refuses bad files; both ceiling agents run.
#include <gtest/gtest.h>

#include "core/errors.h"
#include "core/io/safetensors.h"
#include "core/search/agent_factory.h"
#include "core/field/ceiling_table.h"
#include "core/search/proreff_planner.h"
#include "core/search/search_world.h"
#include "core/search/shell_samples.h"
#include "core/search/simulator.h"
#include "core/synthhouse/synth_encoders.h"
#include "search_test_world.h"

using namespace proreff;
using namespace proreff::test;

namespace {

SearchWorldOptions dinoOnly() {
    SearchWorldOptions o;
    o.encoders = {"synth-dino"};
    o.goals = false;
    return o;
}

Eigen::VectorXf text(const std::string& word) {
    return createWorldEncoder("synth-dino")->encodeText(word).normalized();
}

/// A kettle (box +-0.1 m) at (1, 0, 1), seen from v0 (at x = -5) and v1 (at x = 8); v2 (at
/// x = 20, next to v1) sees nothing. v0 sees a kettle point, a towel 0.11 m from it (the 0.1 m
/// shell), a cup 1 m from it (the 1 m shell) and a lamp 2 m away (no shell); v1 sees another
/// kettle point and a cup 1 m from it.
class CeilingTest : public ::testing::Test {
  protected:
    void SetUp() override {
        world_ = std::make_unique<SearchTestWorld>(dir_.path() / "data");
        world_->addViewpoint(-5, 0);
        world_->addViewpoint(8, 0);
        world_->addViewpoint(20, 0);
        world_->link(0, 1);
        world_->link(1, 2);
        world_->addObject("kettle", {1, 0, 1});
        world_->addPoint(0, {1.f, 0.f, 1.f}, 1.f, "kettle", "synth-dino");
        world_->addPoint(0, {1.f, 0.f, 1.11f}, 1.f, "towel", "synth-dino");
        world_->addPoint(0, {1.f, 1.f, 1.f}, 1.f, "cup", "synth-dino");
        world_->addPoint(0, {1.f, 2.f, 1.f}, 1.f, "lamp", "synth-dino");
        world_->addPoint(1, {1.02f, 0.f, 1.f}, 1.f, "kettle", "synth-dino");
        world_->addPoint(1, {1.02f, 0.f, 2.f}, 1.f, "cup", "synth-dino");
        world_->write();
        options_.boxMargin = 0;
    }
    TempDir dir_;
    std::unique_ptr<SearchTestWorld> world_;
    ShellOptions options_;
};

TEST_F(CeilingTest, PairsComeFromOneObservationAtTheLevelsDistance) {
    const SearchWorld world(world_->root(), "mini", dinoOnly());
    ShellSampler sampler(768, options_);
    sampler.addWorld(world, "synth-dino", {"kettle"});
    EXPECT_EQ(sampler.targetPoints("kettle"), 2u);
    // Level 0.1 m: the towel, from v0 only. Level 1 m: v0's cup and v1's cup; pooled over
    // observations, v0's kettle point would pair with v1's cup as well (4 pairs).
    EXPECT_EQ(sampler.pairs("kettle", 0), 1u);
    EXPECT_EQ(sampler.pairs("kettle", 1), 2u);
    EXPECT_EQ(sampler.categories(), std::vector<std::string>{"kettle"});
    KMeansOptions k1;
    k1.k = 1;
    const ClusterSummary near = sampler.summary("kettle", 0, k1);
    EXPECT_GT(near.centroids.row(0).dot(text("towel").transpose()), 0.999f);
    const ClusterSummary far = sampler.summary("kettle", 1, k1);
    EXPECT_GT(far.centroids.row(0).dot(text("cup").transpose()), 0.999f);
    EXPECT_LT(far.centroids.row(0).dot(text("lamp").transpose()), 0.9f);
    EXPECT_THROW(sampler.summary("kettle", 0, KMeansOptions{}), std::invalid_argument);  // K 10
}

TEST_F(CeilingTest, TheBoxMarginAndTheCapAreHonoured) {
    const SearchWorld world(world_->root(), "mini", dinoOnly());
    ShellOptions grown = options_;
    grown.boxMargin = 0.02;  // the towel 0.11 m above the centre is now inside the kettle's box
    ShellSampler sampler(768, grown);
    sampler.addWorld(world, "synth-dino", {"kettle"});
    EXPECT_EQ(sampler.targetPoints("kettle"), 3u);
    ShellOptions capped = options_;
    capped.sampleCap = 1;
    ShellSampler few(768, capped);
    few.addWorld(world, "synth-dino", {"kettle"});
    EXPECT_EQ(few.pairs("kettle", 1), 2u);  // seen
    KMeansOptions k1;
    k1.k = 1;
    EXPECT_EQ(few.summary("kettle", 1, k1).sizes.at(0), 1);  // kept
    EXPECT_THROW(ShellSampler(768, ShellOptions{{}, 0.25}), std::invalid_argument);
    EXPECT_THROW(ShellSampler(512, options_).addWorld(world, "synth-dino"), std::invalid_argument);
}

CeilingTable tableOf(const ShellSampler& sampler, int k) {
    CeilingTable t;
    t.radii = sampler.options().radii;
    t.dim = sampler.dim();
    t.clusters = k;
    t.shellWidth = sampler.options().shellWidth;
    t.encoder = "synth-dino";
    t.source = "the test world";
    KMeansOptions o;
    o.k = k;
    for (const std::string& c : sampler.categories())
        for (size_t l = 0; l < t.radii.size(); ++l) {
            t.levels[c].push_back(sampler.summary(c, l, o));
            t.pairs[c].push_back(sampler.pairs(c, l));
        }
    return t;
}

TEST_F(CeilingTest, TheTableRoundTripsAndRefusesBadFiles) {
    const SearchWorld world(world_->root(), "mini", dinoOnly());
    ShellSampler sampler(768, options_);
    sampler.addWorld(world, "synth-dino", {"kettle"});
    const CeilingTable table = tableOf(sampler, 1);
    const auto file = dir_.path() / "ceiling.safetensors";
    writeCeilingTable(file, table);
    const CeilingTable back = readCeilingTable(file);
    EXPECT_EQ(back.radii, table.radii);
    EXPECT_EQ(back.clusters, 1);
    EXPECT_EQ(back.source, "the test world");
    EXPECT_EQ(back.pairs.at("kettle"), (std::vector<size_t>{1, 2}));
    ASSERT_EQ(back.of("kettle").size(), 2u);
    EXPECT_TRUE(back.of("kettle")[1].centroids.isApprox(table.levels.at("kettle")[1].centroids));
    try {
        back.of("kettel");
        FAIL() << "an unknown category was accepted";
    } catch (const DataError& e) {
        EXPECT_NE(std::string(e.what()).find("nearest: kettle"), std::string::npos) << e.what();
    }
    // Not unit: refused, naming the file.
    CeilingTable bad = table;
    bad.levels.at("kettle")[0].centroids *= 2;
    const auto badFile = dir_.path() / "bad.safetensors";
    writeCeilingTable(badFile, bad);
    EXPECT_THROW(readCeilingTable(badFile), DataError);
    writeSafeTensors(badFile, {});
    EXPECT_THROW(readCeilingTable(badFile), DataError);
    bad = table;
    bad.radii = {0.1};
    EXPECT_THROW(writeCeilingTable(badFile, bad), std::invalid_argument);
}

TEST_F(CeilingTest, BothCeilingAgentsRunAndTheEmpiricalOneChecksItsTable) {
    const SearchWorld world(world_->root(), "mini", dinoOnly());
    ShellSampler sampler(768, options_);
    sampler.addWorld(world, "synth-dino", {"kettle"});
    const auto file = dir_.path() / "ceiling.safetensors";
    writeCeilingTable(file, tableOf(sampler, 1));
    AgentParams params;
    params.clusters = 1;
    params.sphereOffsets = 10;
    EXPECT_THROW(createAgent("proreff-empirical", params), UsageError);  // no table given
    params.empiricalTable = file.string();
    const Challenge challenge = world_->challenge("v2", {"v0"});
    for (const char* name : {"proreff-empirical", "proreff-gt"}) {
        auto agent = createAgent(name, params);
        EXPECT_EQ(agent->name(), name);
        const Episode e = runEpisode(world, challenge, *agent);
        EXPECT_TRUE(e.success) << name;  // v1's spin sees the kettle
        EXPECT_EQ(e.path, (std::vector<std::string>{"v2", "v1"})) << name;
        ASSERT_FALSE(e.decisions.empty());
        EXPECT_EQ(e.decisions.front().info.levelCosts.size(), 2u) << name;
    }
    AgentParams other = params;
    other.radii = {0.5, 1.0};
    EXPECT_THROW(createAgent("proreff-empirical", other), UsageError);
    other = params;
    other.clusters = 2;
    EXPECT_THROW(createAgent("proreff-empirical", other), UsageError);
    // A target the table never measured runs as the no-field planner (said on stderr).
    auto agent = createAgent("proreff-empirical", params);
    const Episode e = runEpisode(world, world_->challenge("v2", {"v0"}, "towel"), *agent);
    EXPECT_EQ(e.path.front(), "v2");
    EXPECT_GE(e.steps, 1);
}

}  // namespace
