// The humans beside each agent on the challenges the humans played (BenchmarkTables::humanPaired):
// restricted to those challenges, per-challenge means first, with bootstrap intervals, in the
// markdown and the JSON, and absent without human episodes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/search/benchmark_table.h"

using namespace proreff;

namespace {

Episode episode(const std::string& agent, const std::string& challenge, bool success, double spl,
                double tau = 0.3) {
    Episode e;
    e.agent = agent;
    e.challenge = challenge;
    e.success = success;
    e.spl = spl;
    e.splRegion = spl;
    e.tau = tau;
    return e;
}

/// Humans played c1 (two participants) and c3 of four challenges; bfs and proreff ran all four
/// with two seeds (proreff also at tau 0.2, which Table I leaves out); dfs ran only c2 and c4;
/// the control proreff-blind ran c3 once.
std::vector<Episode> episodes() {
    return {episode("human", "c1", true, 0.8),         episode("human", "c1", false, 0.0),
            episode("human", "c3", true, 0.6),

            episode("bfs", "c1", true, 0.5),           episode("bfs", "c1", false, 0.0),
            episode("bfs", "c2", true, 1.0),           episode("bfs", "c2", true, 1.0),
            episode("bfs", "c3", false, 0.0),          episode("bfs", "c3", true, 0.3),
            episode("bfs", "c4", true, 0.9),           episode("bfs", "c4", true, 0.9),

            episode("proreff", "c1", true, 1.0),       episode("proreff", "c1", true, 0.8),
            episode("proreff", "c2", false, 0.0),      episode("proreff", "c2", false, 0.0),
            episode("proreff", "c3", true, 0.7),       episode("proreff", "c3", false, 0.0),
            episode("proreff", "c4", true, 0.5),       episode("proreff", "c4", true, 0.5),
            episode("proreff", "c1", false, 0.0, 0.2),

            episode("dfs", "c2", true, 0.4),           episode("dfs", "c4", true, 0.4),

            episode("proreff-blind", "c3", true, 0.2)};
}

const HumanPaired& rowOf(const BenchmarkTables& t, const std::string& agent) {
    const auto it = std::find_if(t.humanPaired.begin(), t.humanPaired.end(),
                                 [&](const HumanPaired& h) { return h.agent == agent; });
    if (it == t.humanPaired.end()) throw std::runtime_error("no human-paired row for " + agent);
    return *it;
}

void expectContains(const Interval& ci, double v) {
    EXPECT_LE(ci.lo, v + 1e-12);
    EXPECT_GE(ci.hi, v - 1e-12);
}

}  // namespace

TEST(HumanPaired, AgentsBesideHumansOnTheChallengesTheyPlayed) {
    const BenchmarkTables t = computeTables(episodes());
    // Every Table I row but the humans', controls included, in Table I's order.
    ASSERT_EQ(t.humanPaired.size(), 4u);
    EXPECT_EQ(t.humanPaired[0].agent, "bfs");
    EXPECT_EQ(t.humanPaired[1].agent, "dfs");
    EXPECT_EQ(t.humanPaired[2].agent, "proreff");
    EXPECT_EQ(t.humanPaired[3].agent, "proreff-blind");
    EXPECT_TRUE(t.humanPaired[3].control);
    EXPECT_FALSE(t.humanPaired[2].control);

    // Humans per challenge: c1 SR 0.5, SPL 0.4 (two participants, one unit); c3 SR 1, SPL 0.6.
    const HumanPaired& bfs = rowOf(t, "bfs");
    EXPECT_EQ(bfs.label, "BFS");
    EXPECT_EQ(bfs.challenges, 2);  // c1 and c3, not all four bfs ran
    EXPECT_DOUBLE_EQ(bfs.humanSr, 0.75);
    EXPECT_DOUBLE_EQ(bfs.humanSpl, 0.5);  // not the episode mean 1.4 / 3 of Table I's row
    EXPECT_DOUBLE_EQ(bfs.agentSr, 0.5);   // c1: 0.5, c3: 0.5 (bfs's Table I SR is 0.75)
    EXPECT_DOUBLE_EQ(bfs.agentSpl, 0.2);  // c1: 0.25, c3: 0.15
    EXPECT_DOUBLE_EQ(bfs.splDifference, 0.3);
    EXPECT_DOUBLE_EQ(bfs.srDifference, 0.25);
    expectContains(bfs.splDifferenceCi, bfs.splDifference);
    EXPECT_LT(bfs.splDifferenceCi.lo, bfs.splDifferenceCi.hi);
    // Two units (c1: +0.15, c3: +0.45): every resampled mean lies between them.
    EXPECT_GE(bfs.splDifferenceCi.lo, 0.15 - 1e-12);
    EXPECT_LE(bfs.splDifferenceCi.hi, 0.45 + 1e-12);
    expectContains(bfs.srDifferenceCi, bfs.srDifference);
    expectContains(bfs.humanSplCi, bfs.humanSpl);
    EXPECT_GE(bfs.humanSplCi.lo, 0.4 - 1e-12);
    EXPECT_LE(bfs.humanSplCi.hi, 0.6 + 1e-12);
    expectContains(bfs.agentSplCi, bfs.agentSpl);
    expectContains(bfs.humanSrCi, bfs.humanSr);
    expectContains(bfs.agentSrCi, bfs.agentSr);
    EXPECT_DOUBLE_EQ(bfs.agentSrCi.lo, 0.5);  // the same SR on both challenges
    EXPECT_DOUBLE_EQ(bfs.agentSrCi.hi, 0.5);

    // ProReFF at Table I's tau only: c1 SPL 0.9, c3 SPL 0.35.
    const HumanPaired& ours = rowOf(t, "proreff");
    EXPECT_EQ(ours.challenges, 2);
    EXPECT_DOUBLE_EQ(ours.humanSpl, 0.5);
    EXPECT_DOUBLE_EQ(ours.agentSr, 0.75);
    EXPECT_DOUBLE_EQ(ours.agentSpl, 0.625);
    EXPECT_DOUBLE_EQ(ours.splDifference, -0.125);
    expectContains(ours.splDifferenceCi, ours.splDifference);
    // The same pairing as ProReFF minus the humans, with the sign turned.
    const auto againstHumans = std::find_if(t.paired.begin(), t.paired.end(),
                                            [](const auto& p) { return p.agent == "human"; });
    ASSERT_NE(againstHumans, t.paired.end());
    EXPECT_EQ(againstHumans->challenges, ours.challenges);
    EXPECT_DOUBLE_EQ(againstHumans->splDifference, -ours.splDifference);

    // A control that ran one of the humans' challenges: one unit, a point interval.
    const HumanPaired& blind = rowOf(t, "proreff-blind");
    EXPECT_EQ(blind.challenges, 1);
    EXPECT_DOUBLE_EQ(blind.humanSpl, 0.6);
    EXPECT_DOUBLE_EQ(blind.splDifference, 0.4);
    EXPECT_DOUBLE_EQ(blind.splDifferenceCi.lo, 0.4);
    EXPECT_DOUBLE_EQ(blind.splDifferenceCi.hi, 0.4);

    // Table I's human row is unchanged: every episode, all challenges.
    const auto human = std::find_if(t.table1.begin(), t.table1.end(),
                                    [](const TableRow& r) { return r.agent == "human"; });
    ASSERT_NE(human, t.table1.end());
    EXPECT_EQ(human->episodes, 3);
    EXPECT_DOUBLE_EQ(human->spl, 1.4 / 3);

    // The order of the episodes does not matter, intervals included.
    std::vector<Episode> shuffled = episodes();
    std::mt19937 rng(11);
    std::shuffle(shuffled.begin(), shuffled.end(), rng);
    EXPECT_EQ(formatTablesJson(computeTables(shuffled)), formatTablesJson(t));
}

TEST(HumanPaired, AgentWithoutTheHumansChallengesGetsNoFigures) {
    const BenchmarkTables t = computeTables(episodes());
    const HumanPaired& dfs = rowOf(t, "dfs");
    EXPECT_EQ(dfs.challenges, 0);
    for (double v : {dfs.humanSr, dfs.humanSpl, dfs.agentSr, dfs.agentSpl, dfs.srDifference,
                     dfs.splDifference})
        EXPECT_TRUE(std::isnan(v)) << v;
    for (const Interval& ci : {dfs.humanSrCi, dfs.humanSplCi, dfs.agentSrCi, dfs.agentSplCi,
                               dfs.srDifferenceCi, dfs.splDifferenceCi}) {
        EXPECT_TRUE(std::isnan(ci.lo));
        EXPECT_TRUE(std::isnan(ci.hi));
    }
    const std::string md = formatTablesMarkdown(t);
    EXPECT_NE(md.find("| DFS | 0 | - | - | - | - | - | - |\n"), std::string::npos) << md;
    const nlohmann::json j = nlohmann::json::parse(formatTablesJson(t));
    const nlohmann::json& row = j["human_paired"][1];
    EXPECT_EQ(row["agent"], "dfs");
    EXPECT_EQ(row["challenges"], 0);
    for (const char* key : {"human_sr", "agent_sr", "human_spl", "agent_spl", "sr_difference",
                            "spl_difference", "spl_difference_ci95", "human_spl_ci95"})
        EXPECT_TRUE(row[key].is_null()) << key << ": " << row[key];
}

TEST(HumanPaired, MarkdownAndJsonCarryTheSection) {
    const BenchmarkTables t = computeTables(episodes());
    const std::string md = formatTablesMarkdown(t);
    const std::string title =
        "Humans beside each agent on the challenges the humans played (paired; 95% bootstrap "
        "intervals over challenges)";
    const size_t at = md.find(title);
    ASSERT_NE(at, std::string::npos) << md;
    EXPECT_GT(at, md.find("ProReFF minus each agent"));  // after the existing sections
    EXPECT_NE(md.find("| agent | challenges | human SR | agent SR | human SPL | agent SPL | "
                      "human minus agent SPL | 95% |\n"),
              std::string::npos)
        << md;
    // Values with their intervals, in %; the difference signed, its interval in the last column.
    EXPECT_NE(md.find("| BFS | 2 | 75.0 ["), std::string::npos) << md;
    EXPECT_NE(md.find("| 50.0 [50.0, 50.0] | 50.0 ["), std::string::npos) << md;
    EXPECT_NE(md.find("| +30.0 | [15.0, 45.0] |\n"), std::string::npos) << md;
    EXPECT_NE(md.find("| ProReFF | 2 | 75.0 ["), std::string::npos) << md;
    EXPECT_NE(md.find("| -12.5 | ["), std::string::npos) << md;
    EXPECT_NE(md.find("| ProReFF, query-blind field | 1 | 100.0 [100.0, 100.0] |"),
              std::string::npos)
        << md;

    const nlohmann::json j = nlohmann::json::parse(formatTablesJson(t));
    ASSERT_TRUE(j["human_paired"].is_array());
    ASSERT_EQ(j["human_paired"].size(), 4u);
    const nlohmann::json& bfs = j["human_paired"][0];
    EXPECT_EQ(bfs["agent"], "bfs");
    EXPECT_EQ(bfs["label"], "BFS");
    EXPECT_EQ(bfs["control"], false);
    EXPECT_EQ(bfs["challenges"], 2);
    EXPECT_DOUBLE_EQ(bfs["human_spl"].get<double>(), 0.5);
    EXPECT_DOUBLE_EQ(bfs["agent_spl"].get<double>(), 0.2);
    EXPECT_DOUBLE_EQ(bfs["human_sr"].get<double>(), 0.75);
    EXPECT_DOUBLE_EQ(bfs["agent_sr"].get<double>(), 0.5);
    EXPECT_DOUBLE_EQ(bfs["spl_difference"].get<double>(), 0.3);
    EXPECT_DOUBLE_EQ(bfs["sr_difference"].get<double>(), 0.25);
    ASSERT_EQ(bfs["spl_difference_ci95"].size(), 2u);
    EXPECT_LE(bfs["spl_difference_ci95"][0].get<double>(), 0.3);
    EXPECT_GE(bfs["spl_difference_ci95"][1].get<double>(), 0.3);
    for (const char* key : {"human_sr_ci95", "agent_sr_ci95", "human_spl_ci95", "agent_spl_ci95",
                            "sr_difference_ci95"})
        EXPECT_EQ(bfs[key].size(), 2u) << key;
    EXPECT_EQ(j["human_paired"][3]["control"], true);
}

TEST(HumanPaired, AbsentWithoutHumanEpisodes) {
    std::vector<Episode> agentsOnly;
    for (const Episode& e : episodes())
        if (e.agent != "human") agentsOnly.push_back(e);
    const BenchmarkTables t = computeTables(agentsOnly);
    EXPECT_TRUE(t.humanPaired.empty());
    EXPECT_FALSE(t.table1.empty());
    EXPECT_EQ(formatTablesMarkdown(t).find("Humans beside"), std::string::npos);
    const nlohmann::json j = nlohmann::json::parse(formatTablesJson(t));
    ASSERT_TRUE(j.contains("human_paired"));
    EXPECT_TRUE(j["human_paired"].is_array());
    EXPECT_TRUE(j["human_paired"].empty());
    // Only the humans' episodes: nothing to pair them with.
    EXPECT_TRUE(computeTables({episode("human", "c1", true, 0.5)}).humanPaired.empty());
}
