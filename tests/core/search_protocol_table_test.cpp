// The protocol sensitivity table (core/search/protocol_table.h): the success region's share of a
// building per stop test, and the table's cells, rank and paired rows.
#include <gtest/gtest.h>

#include "core/errors.h"
#include "core/search/protocol_table.h"
#include "search_test_world.h"

using namespace proreff;
using namespace proreff::test;

namespace {

Episode episode(const std::string& agent, const std::string& challenge, double spl) {
    Episode e;
    e.agent = agent;
    e.challenge = challenge;
    e.spl = spl;
    e.success = spl > 0;
    return e;
}

TEST(ProtocolTable, TheSuccessRegionShareCountsGoalsAndPassingSpins) {
    TempDir dir;
    SearchTestWorld w(dir.path() / "data");
    for (int i = 0; i < 4; ++i) w.addViewpoint(2.0 * i, 0);
    for (int i = 0; i < 3; ++i) w.link(i, i + 1);
    w.addObject("kettle", {6.4, 0, 0.9});
    w.addPoint(1, {2.5f, 1.f, 1.f}, 0.7f);  // v1's spin passes tau_stop 0.55 (its best patch)
    w.addPoint(2, {4.5f, 1.f, 1.f}, 0.5f);  // v2's does not
    w.write();
    ChallengeSet set;
    set.challenges.push_back(w.challenge("v0", {"v3"}));
    // v3 (goal) and v1 (spin): half of the four viewpoints.
    EXPECT_DOUBLE_EQ(meanSuccessShare(w.root(), set, "synth-dino", 0.55, StopTest::Patch), 0.5);
    EXPECT_DOUBLE_EQ(meanSuccessShare(w.root(), set, "synth-dino", 0.75, StopTest::Patch), 0.25);
    set.challenges.front().goals = {"v9"};
    EXPECT_THROW(meanSuccessShare(w.root(), set, "synth-dino", 0.55, StopTest::Patch), DataError);
}

TEST(ProtocolTable, CellsRankAndPairedRows) {
    std::vector<ProtocolRun> runs(2);
    runs[0].step = "decision", runs[0].observe = "path", runs[0].stopTest = "patch";
    runs[1].step = "edge", runs[1].observe = "destination", runs[1].stopTest = "image";
    runs[0].regionShare = 0.12;
    runs[0].tables = computeTables({episode("proreff", "c0", 0.6), episode("dfs", "c0", 0.4),
                                    episode("proreff-nofield", "c0", 0.5)});
    runs[1].tables = computeTables({episode("proreff", "c0", 0.2), episode("dfs", "c0", 0.4),
                                    episode("proreff-nofield", "c0", 0.3)});
    const std::string md = formatProtocolMarkdown(runs);
    EXPECT_NE(md.find("| decision / path / patch | edge / destination / image |"),
              std::string::npos)
        << md;
    EXPECT_NE(md.find("| *success region, % of a building* | 12.0 | - |"), std::string::npos) << md;
    EXPECT_NE(md.find("| ProReFF | 60.0 (100.0) | 20.0 (100.0) |"), std::string::npos) << md;
    EXPECT_NE(md.find("| *ProReFF's SPL rank among the agents* | 1 of 2 | 2 of 2 |"),
              std::string::npos)
        << md;
    EXPECT_NE(md.find("| *ProReFF minus ProReFF planner, no field* | +10.0"), std::string::npos)
        << md;
    // Controls sit below the agents.
    EXPECT_LT(md.find("| DFS |"), md.find("| ProReFF planner, no field |"));
    EXPECT_NE(formatProtocolJson(runs).find("\"proreff_rank\": 2"), std::string::npos);
    EXPECT_THROW(formatProtocolMarkdown({}), UsageError);
}

}  // namespace
