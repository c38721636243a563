// The decision analysis of `proreff decisions` (core/search/decision_analysis.h) on hand-made
// episodes in a two-floor building whose every figure is counted by hand below, and the floors
// of a hand-made data folder.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "core/errors.h"
#include "core/search/decision_analysis.h"
#include "core/search/floor_grounds.h"
#include "core/world/connectivity.h"
#include "core/world/data_folder.h"
#include "world_test_util.h"

using namespace proreff;
using namespace proreff::test;

namespace {

/// Floor 0 (ground 0 m): v0, v1, v2; floor 1 (ground 3 m): v3, v4. A point from 2.7 m up (3 m
/// less the 0.3 m slack) is on floor 1.
BuildingFloors twoFloors() {
    BuildingFloors f;
    f.viewpoints = {{"v0", 0}, {"v1", 0}, {"v2", 0}, {"v3", 1}, {"v4", 1}};
    f.grounds = {0.0, 3.0};
    f.slack = 0.3;
    return f;
}

const Eigen::Vector3f kNone = Eigen::Vector3f::Constant(NAN);

StepRecord step(int n, const std::string& at, const std::string& to,
                std::vector<std::string> passed, const std::string& mode, int level,
                const Eigen::Vector3f& goal) {
    StepRecord s;
    s.step = n;
    s.at = at;
    s.to = to;
    s.passed = std::move(passed);
    s.info.mode = mode;
    s.info.level = level;
    s.info.goalPoint = goal;
    return s;
}

Episode episode(const std::string& agent, double tau, const std::string& start,
                std::vector<std::string> goals, bool multiFloor, std::vector<StepRecord> steps,
                const std::string& challenge) {
    Episode e;
    e.agent = agent;
    e.tau = tau;
    e.scan = "mini";
    e.challenge = challenge;
    e.start = start;
    e.goals = std::move(goals);
    e.multiFloor = multiFloor;
    e.decisions = std::move(steps);
    e.steps = int(e.decisions.size());
    return e;
}

/// ProReFF at tau 0.3 on three multi-floor episodes (target beside v4, on floor 1, start on
/// floor 0):
///   A: v0 -> v1 (explore, level 1, goal point on floor 0); v1 -> v3 through v2 (explore,
///      level 0, goal point at 2.8 m: floor 1) reaches floor 1 at decision 2; v3 -> v4 (exploit,
///      no level, goal point on floor 1), the only decision made on a target floor.
///   B: v0 -> v2 through v1 (fallback, level 1, no goal point); stop (no level): never on floor 1.
///   E: v2 -> v1 (explore, level 0, goal point on floor 0); v1 -> v2 (explore, level 0, none);
///      v2 -> v4 through v3 (explore, level 1, goal point on floor 1): reaches it at decision 3.
/// Decisions made on another floor than the target's: A1, A2, B1, B2, E1, E2, E3 = 7.
std::vector<Episode> proreffEpisodes() {
    return {
        episode("proreff", 0.3, "v0", {"v4"}, true,
                {step(1, "v0", "v1", {"v1"}, "explore", 1, {2, 0, 0.5}),
                 step(2, "v1", "v3", {"v2", "v3"}, "explore", 0, {2, 0, 2.8}),
                 step(3, "v3", "v4", {"v4"}, "exploit", -1, {4, 0, 3.9})},
                "mini-A"),
        episode("proreff", 0.3, "v0", {"v4"}, true,
                {step(1, "v0", "v2", {"v1", "v2"}, "fallback", 1, kNone),
                 step(2, "v2", "", {}, "stop", -1, kNone)},
                "mini-B"),
        episode("proreff", 0.3, "v2", {"v4"}, true,
                {step(1, "v2", "v1", {"v1"}, "explore", 0, {0, 0, 0.5}),
                 step(2, "v1", "v2", {"v2"}, "explore", 0, kNone),
                 step(3, "v2", "v4", {"v3", "v4"}, "explore", 1, {4, 0, 3.5})},
                "mini-E"),
    };
}

const AgentDecisions* findRow(const std::vector<AgentDecisions>& rows, const std::string& agent,
                              std::optional<double> tau) {
    for (const AgentDecisions& r : rows)
        if (r.agent == agent && r.tau == tau) return &r;
    return nullptr;
}

}  // namespace

TEST(FloorGrounds, FloorAtHeightTakesTheHighestFloorAtOrBelowWithSlack) {
    const std::vector<double> grounds{0.0, 3.0};
    EXPECT_EQ(floorAtHeight(grounds, -1.0, 0.3), 0);
    EXPECT_EQ(floorAtHeight(grounds, 2.69, 0.3), 0);
    EXPECT_EQ(floorAtHeight(grounds, 2.7, 0.3), 1);
    EXPECT_EQ(floorAtHeight(grounds, 10.0, 0.3), 1);
    EXPECT_EQ(floorAtHeight(grounds, NAN, 0.3), 0);
    EXPECT_EQ(floorAtHeight({}, 5.0, 0.3), 0);
}

TEST(DecisionAnalysis, CountsEveryFigureOfTheHandCountedEpisodes) {
    const BuildingFloors floors = twoFloors();
    DecisionAnalysis analysis;
    for (const Episode& e : proreffEpisodes()) analysis.add(e, floors, "episodes.jsonl");
    const std::vector<AgentDecisions> rows = analysis.rows();
    ASSERT_EQ(rows.size(), 1u);
    const AgentDecisions& r = rows[0];
    EXPECT_EQ(r.agent, "proreff");
    ASSERT_TRUE(r.tau.has_value());
    EXPECT_DOUBLE_EQ(*r.tau, 0.3);
    EXPECT_EQ(r.episodes, 3);

    // On a target floor: A3 alone.
    const RelationFigures& on = r.targetFloor;
    EXPECT_EQ(on.decisions, 1);
    EXPECT_EQ(on.modes, (std::map<std::string, int>{{"exploit", 1}}));
    EXPECT_EQ(on.levels, (std::map<int, int>{{-1, 1}}));
    EXPECT_EQ(on.goalPoints, 1);
    EXPECT_EQ(on.goalPointsOnTarget, 1);
    EXPECT_EQ(on.destinations, 1);
    EXPECT_EQ(on.destinationsOnTarget, 1);

    // On another floor: A1 A2 B1 B2 E1 E2 E3.
    const RelationFigures& off = r.otherFloor;
    EXPECT_EQ(off.decisions, 7);
    EXPECT_EQ(off.modes,
              (std::map<std::string, int>{{"explore", 5}, {"fallback", 1}, {"stop", 1}}));
    // level 0: A2 E1 E2; level 1: A1 B1 E3; none: B2.
    EXPECT_EQ(off.levels, (std::map<int, int>{{-1, 1}, {0, 3}, {1, 3}}));
    // Finite goal points A1 A2 E1 E3, on floor 1: A2 (2.8 m, within the slack) and E3.
    EXPECT_EQ(off.goalPoints, 4);
    EXPECT_EQ(off.goalPointsOnTarget, 2);
    // Destinations v1 v3 v2 v1 v2 v4 (B2 stops), on floor 1: v3 and v4.
    EXPECT_EQ(off.destinations, 6);
    EXPECT_EQ(off.destinationsOnTarget, 2);

    // A reaches floor 1 at decision 2, E at 3, B never.
    EXPECT_EQ(r.reach.episodes, 3);
    EXPECT_EQ(r.reach.steps, (std::vector<int>{2, 3}));
    EXPECT_EQ(r.reach.never(), 1);
    EXPECT_DOUBLE_EQ(r.reach.neverShare(), 1.0 / 3);
    EXPECT_DOUBLE_EQ(r.reach.meanSteps(), 2.5);
    EXPECT_DOUBLE_EQ(r.reach.medianSteps(), 2.5);
    EXPECT_EQ(analysis.multiFloorMismatches(), 0);

    // The order of the episodes does not matter.
    DecisionAnalysis reversed;
    std::vector<Episode> backwards = proreffEpisodes();
    std::reverse(backwards.begin(), backwards.end());
    for (const Episode& e : backwards) reversed.add(e, floors, "episodes.jsonl");
    EXPECT_EQ(formatDecisionsJson(reversed.rows()), formatDecisionsJson(rows));
}

TEST(DecisionAnalysis, RowsPerAgentAndTauInTableOrder) {
    const BuildingFloors floors = twoFloors();
    DecisionAnalysis analysis;
    for (const Episode& e : proreffEpisodes()) analysis.add(e, floors, "f");
    // ProReFF at another tau: a row of its own. BFS at two taus: one row (tau does not change
    // it). A single-floor BFS episode flagged multi-floor: a mismatch, on its target floor from
    // the start (0 decisions to reach it).
    analysis.add(episode("proreff", 0.25, "v0", {"v1"}, false,
                         {step(1, "v0", "v1", {"v1"}, "exploit", -1, {2, 0, 2.6})}, "mini-C"),
                 floors, "f");
    analysis.add(
        episode("bfs", 0.3, "v0", {"v1"}, true,
                {step(1, "v0", "v3", {"v1", "v2", "v3"}, "traverse", -1, kNone)}, "mini-D"),
        floors, "f");
    analysis.add(episode("bfs", 0.25, "v0", {"v1"}, false,
                         {step(1, "v0", "v1", {"v1"}, "traverse", -1, kNone)}, "mini-D2"),
                 floors, "f");
    const std::vector<AgentDecisions> rows = analysis.rows();
    ASSERT_EQ(rows.size(), 3u);
    EXPECT_EQ(rows[0].agent, "bfs");  // knownAgentNames' order: bfs before proreff
    EXPECT_FALSE(rows[0].tau.has_value());
    EXPECT_EQ(rows[1].agent, "proreff");
    EXPECT_DOUBLE_EQ(rows[1].tau.value_or(0), 0.25);
    EXPECT_DOUBLE_EQ(rows[2].tau.value_or(0), 0.3);

    const AgentDecisions* bfs = findRow(rows, "bfs", std::nullopt);
    ASSERT_NE(bfs, nullptr);
    EXPECT_EQ(bfs->episodes, 2);
    EXPECT_EQ(bfs->targetFloor.decisions, 2);  // both made at v0, the goal v1's floor
    EXPECT_EQ(bfs->otherFloor.decisions, 0);
    EXPECT_EQ(bfs->targetFloor.destinations, 2);
    EXPECT_EQ(bfs->targetFloor.destinationsOnTarget, 1);  // v1; not v3
    EXPECT_EQ(bfs->targetFloor.goalPoints, 0);
    EXPECT_TRUE(std::isnan(
        decisionShare(bfs->targetFloor.goalPointsOnTarget, bfs->targetFloor.goalPoints)));
    EXPECT_EQ(bfs->reach.episodes, 1);
    EXPECT_EQ(bfs->reach.steps, (std::vector<int>{0}));
    EXPECT_EQ(analysis.multiFloorMismatches(), 1);

    // 2.6 m lies below floor 1's 2.7 m: a goal point on floor 0, v1's floor.
    const AgentDecisions* low = findRow(rows, "proreff", 0.25);
    ASSERT_NE(low, nullptr);
    EXPECT_EQ(low->targetFloor.goalPointsOnTarget, 1);
    EXPECT_EQ(low->reach.episodes, 0);
    EXPECT_TRUE(std::isnan(low->reach.neverShare()));
    EXPECT_TRUE(std::isnan(low->reach.meanSteps()));
    EXPECT_TRUE(std::isnan(low->reach.medianSteps()));
}

TEST(DecisionAnalysis, MedianOfAnOddCount) {
    FloorReach r;
    r.episodes = 4;
    r.steps = {1, 2, 9};
    EXPECT_DOUBLE_EQ(r.medianSteps(), 2.0);
    EXPECT_DOUBLE_EQ(r.meanSteps(), 4.0);
    EXPECT_DOUBLE_EQ(r.neverShare(), 0.25);
}

TEST(DecisionAnalysis, AViewpointNotInTheBuildingIsADataErrorNamingTheFile) {
    const BuildingFloors floors = twoFloors();
    DecisionAnalysis analysis;
    Episode bad = proreffEpisodes()[0];
    bad.decisions[1].passed.push_back("v9");
    try {
        analysis.add(bad, floors, "runs/episodes.jsonl");
        FAIL() << "no error";
    } catch (const DataError& e) {
        EXPECT_EQ(e.path(), "runs/episodes.jsonl");
        EXPECT_NE(std::string(e.what()).find("'v9'"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("mini-A"), std::string::npos) << e.what();
    }
    EXPECT_TRUE(analysis.rows().empty());  // nothing of the bad episode was added
    Episode badGoal = proreffEpisodes()[0];
    badGoal.goals = {"elsewhere"};
    EXPECT_THROW(analysis.add(badGoal, floors, "f"), DataError);
}

TEST(DecisionAnalysis, MarkdownAndJsonCarryTheFigures) {
    const BuildingFloors floors = twoFloors();
    DecisionAnalysis analysis;
    for (const Episode& e : proreffEpisodes()) analysis.add(e, floors, "f");
    const std::vector<AgentDecisions> rows = analysis.rows();
    const std::string md = formatDecisionsMarkdown(rows);
    EXPECT_NE(md.find("## ProReFF (tau = 0.3)"), std::string::npos) << md;
    EXPECT_NE(md.find("| decisions | 1 | 7 |"), std::string::npos) << md;
    EXPECT_NE(md.find("| mode explore | 0.0% (0) | 71.4% (5) |"), std::string::npos) << md;
    EXPECT_NE(md.find("| level none | 100.0% (1) | 14.3% (1) |"), std::string::npos) << md;
    EXPECT_NE(md.find("| goal point on a target floor | 100.0% (1 of 1) | 50.0% (2 of 4) |"),
              std::string::npos)
        << md;
    EXPECT_NE(md.find("| destination on a target floor | 100.0% (1 of 1) | 33.3% (2 of 6) |"),
              std::string::npos)
        << md;
    EXPECT_NE(md.find("33.3% never stood on a target floor (1 of 3)"), std::string::npos) << md;
    EXPECT_NE(md.find("after 2.5 decisions on average (median 2.5)"), std::string::npos) << md;
    // Modes in the planner's order.
    EXPECT_LT(md.find("mode explore"), md.find("mode fallback"));
    EXPECT_LT(md.find("mode exploit"), md.find("mode explore"));

    const nlohmann::json j = nlohmann::json::parse(formatDecisionsJson(rows));
    EXPECT_EQ(j["format"], "proreff-decisions");
    const nlohmann::json& a = j["agents"][0];
    EXPECT_EQ(a["agent"], "proreff");
    EXPECT_DOUBLE_EQ(a["tau"].get<double>(), 0.3);
    EXPECT_EQ(a["other_floor"]["decisions"], 7);
    EXPECT_EQ(a["other_floor"]["modes"]["explore"]["count"], 5);
    EXPECT_DOUBLE_EQ(a["other_floor"]["levels"]["1"]["share"].get<double>(), 3.0 / 7);
    EXPECT_DOUBLE_EQ(a["other_floor"]["goal_point"]["share"].get<double>(), 0.5);
    EXPECT_EQ(a["target_floor"]["destination"]["on_target_floor"], 1);
    EXPECT_EQ(a["multi_floor"]["never"], 1);
    EXPECT_DOUBLE_EQ(a["multi_floor"]["steps_median"].get<double>(), 2.5);
    EXPECT_EQ(a["multi_floor"]["steps"], nlohmann::json::array({2, 3}));

    // NaN is null: a row without decisions or multi-floor episodes.
    DecisionAnalysis single;
    single.add(episode("bfs", 0.3, "v0", {"v1"}, false, {}, "mini-S"), floors, "f");
    const nlohmann::json s = nlohmann::json::parse(formatDecisionsJson(single.rows()));
    EXPECT_TRUE(s["agents"][0]["tau"].is_null());
    EXPECT_TRUE(s["agents"][0]["multi_floor"]["never_share"].is_null());
    EXPECT_TRUE(s["agents"][0]["target_floor"]["goal_point"]["share"].is_null());
}

TEST(DecisionAnalysis, FloorsOfAHandMadeDataFolderWithOnlyItsGraph) {
    // Two floors 3 m apart, three viewpoints each (a floor needs three, core/world/floors.h);
    // no .house (floors inferred from the graph) and no feature cloud.
    TempDir dir;
    const std::filesystem::path data = dir.path() / "data";
    std::vector<Viewpoint> viewpoints = makeViewpoints(
        {{0, 0, 1.5}, {2, 0, 1.5}, {4, 0, 1.5}, {0, 0, 4.5}, {2, 0, 4.5}, {4, 0, 4.5}});
    for (int i : {0, 1, 3, 4}) link(viewpoints, i, i + 1);
    link(viewpoints, 2, 5);
    writeScanList(scanListPath(data), {"mini"});
    writeConnectivity(connectivityPath(data, "mini"), viewpoints);
    const BuildingFloors f = loadBuildingFloors(data, "mini");
    EXPECT_EQ(f.viewpoints, (std::map<std::string, int>{
                                {"v0", 0}, {"v1", 0}, {"v2", 0}, {"v3", 1}, {"v4", 1}, {"v5", 1}}));
    ASSERT_EQ(f.grounds.size(), 2u);
    EXPECT_NEAR(f.grounds[0], 0.0, 1e-9);  // camera z 1.5 less the camera height
    EXPECT_NEAR(f.grounds[1], 3.0, 1e-9);
    EXPECT_DOUBLE_EQ(f.slack, 0.3);
    EXPECT_EQ(f.pointFloor({1, 0, 2.75f}), 1);
    EXPECT_EQ(f.viewpointFloor("v7"), -1);
    // Another camera height moves the grounds; an unknown scan is the data folder's error.
    EXPECT_NEAR(loadBuildingFloors(data, "mini", 1.0).grounds[1], 3.5, 1e-9);
    EXPECT_THROW(loadBuildingFloors(data, "other"), UsageError);
}
