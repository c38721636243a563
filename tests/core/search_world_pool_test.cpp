// Table I over many worlds (core/search/world_pool.h): worlds weigh equally whatever their
// challenge counts, the hierarchical interval sees the spread between worlds, paired differences
// and the reachable-gain share are computed on shared challenges, and bad input is refused.
#include <gtest/gtest.h>

#include "core/errors.h"
#include "core/search/bootstrap.h"
#include "core/search/world_pool.h"

using namespace proreff;

namespace {

Episode episode(const std::string& agent, const std::string& challenge, double spl,
                bool multiFloor = false, double tau = 0.3) {
    Episode e;
    e.agent = agent;
    e.challenge = challenge;
    e.spl = spl;
    e.success = spl > 0;
    e.multiFloor = multiFloor;
    e.tau = tau;
    return e;
}

/// A world whose `n` challenges give each agent its SPL (challenge i of `prefix`).
WorldEpisodes world(const std::string& label, int n,
                    const std::vector<std::pair<std::string, double>>& spl) {
    WorldEpisodes w{label, {}};
    for (int i = 0; i < n; ++i)
        for (const auto& [agent, value] : spl)
            w.episodes.push_back(
                episode(agent, label + "-" + std::to_string(i), value, i % 2 == 1));
    return w;
}

const PooledRow& row(const PooledTables& t, const std::string& agent) {
    for (const PooledRow& r : t.rows)
        if (r.agent == agent) return r;
    throw std::runtime_error("no row " + agent);
}

const PooledDifference& diff(const PooledTables& t, const std::string& agent) {
    for (const PooledDifference& d : t.differences)
        if (d.agent == agent) return d;
    throw std::runtime_error("no difference " + agent);
}

TEST(WorldPool, WorldsWeighEquallyAndTheIntervalSeesTheirSpread) {
    // World a: 2 challenges at SPL 0.8; world b: 8 challenges at 0.2. Pooling challenges would
    // give 0.32; the mean of world means is 0.5.
    const PooledTables t = poolWorlds({world("a", 2, {{"proreff", 0.8}, {"bfs", 0.5}}),
                                       world("b", 8, {{"proreff", 0.2}, {"bfs", 0.5}})});
    const PooledRow& p = row(t, "proreff");
    EXPECT_DOUBLE_EQ(p.spl.value, 0.5);
    EXPECT_EQ(p.worlds, 2);
    EXPECT_EQ(p.challenges, 10);
    // Every challenge of a world is alike, so only the draw of worlds moves the mean: the
    // replicates are 0.2, 0.5 and 0.8, and the interval spans them.
    EXPECT_DOUBLE_EQ(p.spl.ci.lo, 0.2);
    EXPECT_DOUBLE_EQ(p.spl.ci.hi, 0.8);
    // One world alone: only its challenges move the mean (here not at all).
    EXPECT_DOUBLE_EQ(t.perWorld[1].proreffSpl.ci.lo, t.perWorld[1].proreffSpl.ci.hi);
    const PooledDifference& d = diff(t, "bfs");
    EXPECT_NEAR(d.spl.value, 0.0, 1e-12);  // (0.3 + -0.3) / 2
    EXPECT_NEAR(d.spl.ci.lo, -0.3, 1e-12);
    EXPECT_NEAR(d.spl.ci.hi, 0.3, 1e-12);
    ASSERT_EQ(t.perWorld.size(), 2u);
    EXPECT_DOUBLE_EQ(t.perWorld[0].proreffSpl.value, 0.8);
    EXPECT_NEAR(t.perWorld[1].differences.at(0).spl.value, -0.3, 1e-12);
    EXPECT_EQ(t.perWorld[1].multiFloor, 4);
}

TEST(WorldPool, FloorsAndTausAreSeparated) {
    WorldEpisodes w{"a", {}};
    w.episodes = {episode("proreff", "c0", 0.9), episode("proreff", "c1", 0.1, true),
                  episode("proreff", "c0", 0.0, false, 0.2), episode("bfs", "c0", 0.5),
                  episode("bfs", "c1", 0.5, true)};
    const PooledTables t = poolWorlds({w});
    EXPECT_DOUBLE_EQ(t.tau, 0.3);
    const PooledRow& p = row(t, "proreff");
    EXPECT_EQ(p.episodes, 2);  // the tau 0.2 episode is Table II's
    EXPECT_DOUBLE_EQ(p.spl.value, 0.5);
    EXPECT_DOUBLE_EQ(p.splSingle.value, 0.9);
    EXPECT_DOUBLE_EQ(p.splMulti.value, 0.1);
    EXPECT_NEAR(diff(t, "bfs").splMulti.value, -0.4, 1e-12);
    EXPECT_DOUBLE_EQ(row(poolWorlds({w}, 0.2), "proreff").spl.value, 0.0);
    EXPECT_DOUBLE_EQ(row(poolWorlds({w}, 0.2), "bfs").spl.value, 0.5);
}

TEST(WorldPool, TheReachableShareIsTheRatioOfGainsOnSharedChallenges) {
    const PooledTables t = poolWorlds(
        {world("a", 4, {{"proreff", 0.6}, {"proreff-nofield", 0.5}, {"proreff-empirical", 0.9}}),
         world("b", 4, {{"proreff", 0.5}, {"proreff-nofield", 0.4}, {"proreff-empirical", 0.6}})});
    ASSERT_TRUE(t.reachableShare.has_value());
    EXPECT_NEAR(t.learnedGain.value, 0.1, 1e-12);
    EXPECT_NEAR(t.reachableGain.value, 0.3, 1e-12);  // (0.4 + 0.2) / 2
    EXPECT_NEAR(t.reachableShare->value, 1.0 / 3.0, 1e-12);
    // Replicates draw {a, a}: 0.1 / 0.4, {b, b}: 0.1 / 0.2, or one of each: 0.1 / 0.3.
    EXPECT_NEAR(t.reachableShare->ci.lo, 0.25, 1e-12);
    EXPECT_NEAR(t.reachableShare->ci.hi, 0.5, 1e-12);
    const std::string md = formatPooledMarkdown(t);
    EXPECT_NE(md.find("share of the reachable gain"), std::string::npos) << md;
    EXPECT_NE(md.find("Ceiling: the train split's empirical field"), std::string::npos);
    EXPECT_NE(formatPooledJson(t).find("\"reachable_gain\""), std::string::npos);

    // A ceiling that gains nothing is said to.
    const PooledTables none = poolWorlds(
        {world("a", 4, {{"proreff", 0.6}, {"proreff-nofield", 0.5}, {"proreff-empirical", 0.4}})});
    EXPECT_NE(formatPooledMarkdown(none).find("gains nothing"), std::string::npos);
    EXPECT_FALSE(poolWorlds({world("a", 2, {{"proreff", 0.6}})}).reachableShare.has_value());
}

TEST(WorldPool, BadInputIsRefused) {
    EXPECT_THROW(poolWorlds({}), UsageError);
    EXPECT_THROW(poolWorlds({WorldEpisodes{"a", {}}}), UsageError);
    EXPECT_THROW(poolWorlds({world("a", 1, {{"bfs", 1}}), world("a", 1, {{"bfs", 1}})}),
                 UsageError);
    EXPECT_TRUE(std::isnan(hierarchicalBootstrap({{}, {}}, 1).lo));
}

TEST(WorldPool, TheSameEpisodesGiveTheSameIntervalsInAnyOrder) {
    WorldEpisodes a = world("a", 6, {{"proreff", 0.7}, {"dfs", 0.4}});
    a.episodes[0].spl = 0.1;
    a.episodes[5].spl = 0.95;
    WorldEpisodes reversed = a;
    std::reverse(reversed.episodes.begin(), reversed.episodes.end());
    const WorldEpisodes b = world("b", 3, {{"proreff", 0.2}, {"dfs", 0.3}});
    const PooledTables x = poolWorlds({a, b}), y = poolWorlds({reversed, b});
    EXPECT_EQ(formatPooledJson(x), formatPooledJson(y));
}

}  // namespace
