// Challenge files and episode JSON Lines: round trips, named errors, partial and corrupt lines.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "core/errors.h"
#include "core/search/challenge_io.h"
#include "core/search/episode_io.h"
#include "tests/common/scratch_dir.h"

using namespace proreff;
using namespace proreff::test;
namespace fs = std::filesystem;

namespace {

Episode sampleEpisode(const std::string& agent, const std::string& challenge, bool success) {
    Episode e;
    e.agent = agent;
    e.challenge = challenge;
    e.scan = "scanA";
    e.start = "v0";
    e.target = "teddy bear";
    e.goals = {"v3", "v4"};
    e.path = {"v0", "v1", "v3"};
    e.pathLength = 4.25;
    e.shortest = 4.0;
    e.steps = 2;
    e.success = success;
    e.stopReason = success ? "goal" : "max_steps";
    e.spl = success ? 4.0 / 4.25 : 0.0;
    e.shortestRegion = 3.0;
    e.splRegion = success ? 3.0 / 4.25 : 0.0;
    e.multiFloor = true;
    e.seed = 18446744073709551557ull;
    e.tau = 0.25;
    StepRecord s;
    s.step = 1;
    s.at = "v0";
    s.to = "v3";
    s.passed = {"v1", "v3"};
    s.info.mode = "explore";
    s.info.bestSimilarity = 0.41;
    s.info.level = 1;
    s.info.levelCosts = {0.5, 0.25};
    s.info.runningBest = {0.5, INFINITY};
    s.info.chosenCell = 0;
    s.info.goalPoint = {1, 2, 3};
    CellScore c;
    c.center = {1.5f, 1.5f, 0};
    c.points = 12;
    c.visited = true;
    c.score = {0.3, 0.2};
    s.info.cells = {c};
    s.info.milliseconds = 3.5;
    e.decisions = {s};
    StepRecord stop;
    stop.step = 2;
    stop.at = "v3";
    stop.info.mode = "stop";
    e.decisions.push_back(stop);
    return e;
}

class SearchIoTest : public ScratchDirTest {};

}  // namespace

TEST_F(SearchIoTest, EpisodeLinesRoundTrip) {
    const Episode e = sampleEpisode("proreff", "scanA-0", true);
    const std::string line = formatEpisode(e);
    EXPECT_EQ(line.find('\n'), std::string::npos);
    const Episode b = parseEpisode(line);
    EXPECT_EQ(b.agent, e.agent);
    EXPECT_EQ(b.challenge, e.challenge);
    EXPECT_EQ(b.target, e.target);
    EXPECT_EQ(b.goals, e.goals);
    EXPECT_EQ(b.path, e.path);
    EXPECT_EQ(b.pathLength, e.pathLength);
    EXPECT_EQ(b.shortest, e.shortest);
    EXPECT_EQ(b.spl, e.spl);  // bit-exact doubles
    EXPECT_EQ(b.shortestRegion, e.shortestRegion);
    EXPECT_EQ(b.splRegion, e.splRegion);
    EXPECT_EQ(b.steps, 2);
    EXPECT_EQ(b.stopReason, "goal");
    EXPECT_TRUE(b.multiFloor);
    EXPECT_EQ(b.seed, e.seed);
    EXPECT_EQ(b.tau, 0.25);
    ASSERT_EQ(b.decisions.size(), 2u);
    const DecisionInfo& i = b.decisions[0].info;
    EXPECT_EQ(b.decisions[0].passed, e.decisions[0].passed);
    EXPECT_EQ(i.mode, "explore");
    EXPECT_EQ(i.level, 1);
    EXPECT_EQ(i.levelCosts, e.decisions[0].info.levelCosts);
    EXPECT_TRUE(std::isnan(i.runningBest[1]));  // non-finite numbers are written as null
    EXPECT_EQ(i.goalPoint, e.decisions[0].info.goalPoint);
    ASSERT_EQ(i.cells.size(), 1u);
    EXPECT_EQ(i.cells[0].points, 12);
    EXPECT_TRUE(i.cells[0].visited);
    EXPECT_EQ(i.cells[0].score, (std::vector<double>{0.3, 0.2}));
    EXPECT_TRUE(std::isnan(b.decisions[1].info.goalPoint.x()));
    EXPECT_EQ(b.decisions[1].to, "");

    Episode unreachable = e;
    unreachable.shortest = INFINITY;
    EXPECT_TRUE(std::isinf(parseEpisode(formatEpisode(unreachable)).shortest));
    // The minimal record (agent, scan, start, target, goals, path, lengths, success) reads too.
    const Episode m = parseEpisode(
        R"({"agent":"human","scan":"s","start":"a","target":"cup","goals":["b"],"path":["a","b"],)"
        R"("path_length":2.0,"steps":1,"success":true,"spl":1.0,"multi_floor":false})");
    EXPECT_EQ(m.challenge, "s/a/cup");
    EXPECT_TRUE(std::isnan(m.splRegion));  // absent: not a zero
    EXPECT_THROW(parseEpisode(R"({"agent":"x"})"), std::invalid_argument);
    EXPECT_THROW(parseEpisode("[1,2]"), std::invalid_argument);
    // A number JSON cannot hold (found by the fuzz smoke test): a named error, not a crash.
    EXPECT_THROW(parseEpisode(R"({"agent":"x","spl":1e999999})"), std::invalid_argument);
    EXPECT_THROW(parseChallenges(R"({"format":"proreff-challenges","seed":1e999999})", "c.json"),
                 DataError);
}

TEST_F(SearchIoTest, APartialLastLineIsReportedAndCutOnResume) {
    const fs::path f = file("episodes.jsonl");
    {
        EpisodeLog log(f);
        log.append(sampleEpisode("bfs", "a", true));
        log.append(sampleEpisode("bfs", "b", false));
    }
    const std::string two = readBytes(f);
    const std::string third = formatEpisode(sampleEpisode("bfs", "c", true));
    writeBytes("episodes.jsonl", two + third.substr(0, third.size() / 2));  // killed mid-write
    const EpisodeFile r = readEpisodeFile(f);
    EXPECT_EQ(r.episodes.size(), 2u);
    EXPECT_TRUE(r.badLastLine);
    EXPECT_NE(r.lastLineProblem.find("line 3"), std::string::npos) << r.lastLineProblem;
    EXPECT_EQ(r.goodBytes, two.size());
    const EpisodeFile resumed = resumeEpisodeFile(f, false);
    EXPECT_EQ(resumed.episodes.size(), 2u);
    EXPECT_TRUE(resumed.episodes[0].decisions.empty());
    EXPECT_EQ(readBytes(f), two);
    {
        EpisodeLog log(f);
        log.append(sampleEpisode("bfs", "c", true));
    }
    const EpisodeFile after = readEpisodeFile(f);
    EXPECT_FALSE(after.badLastLine);
    ASSERT_EQ(after.episodes.size(), 3u);
    EXPECT_EQ(after.episodes[2].challenge, "c");
    EXPECT_EQ(after.episodes[0].decisions.size(), 2u);
}

TEST_F(SearchIoTest, ReadingWithoutCellsKeepsTheDecisions) {
    const fs::path f = file("episodes.jsonl");
    writeBytes("episodes.jsonl", formatEpisode(sampleEpisode("proreff", "a", true)) + "\n");
    ASSERT_EQ(readEpisodeFile(f).episodes.at(0).decisions.at(0).info.cells.size(), 1u);
    const EpisodeFile r = readEpisodeFile(f, true, false);
    ASSERT_EQ(r.episodes.at(0).decisions.size(), 2u);
    const DecisionInfo& info = r.episodes[0].decisions[0].info;
    EXPECT_TRUE(info.cells.empty());
    EXPECT_EQ(info.mode, "explore");
    EXPECT_EQ(info.level, 1);
    EXPECT_EQ(info.goalPoint, Eigen::Vector3f(1, 2, 3));
}

TEST_F(SearchIoTest, ACompleteLastLineWithoutItsNewlineIsKeptAndEnded) {
    const fs::path f = file("episodes.jsonl");
    writeBytes("episodes.jsonl", formatEpisode(sampleEpisode("dfs", "a", true)));
    EXPECT_EQ(readEpisodeFile(f).episodes.size(), 1u);
    {
        EpisodeLog log(f);
        log.append(sampleEpisode("dfs", "b", true));
    }
    EXPECT_EQ(readEpisodeFile(f).episodes.size(), 2u);
}

TEST_F(SearchIoTest, ACorruptMiddleLineNamesFileAndLine) {
    const fs::path f = file("episodes.jsonl");
    writeBytes("episodes.jsonl", formatEpisode(sampleEpisode("dfs", "a", true)) + "\n{oops\n" +
                                     formatEpisode(sampleEpisode("dfs", "b", true)) + "\n");
    try {
        readEpisodeFile(f);
        FAIL() << "no error";
    } catch (const DataError& e) {
        EXPECT_EQ(e.path(), f.string());
        EXPECT_NE(e.problem().find("line 2"), std::string::npos) << e.what();
    }
    EXPECT_TRUE(readEpisodeFile(file("missing.jsonl")).episodes.empty());
}

TEST_F(SearchIoTest, ChallengesRoundTripAndBadEntriesAreNamed) {
    ChallengeSet set;
    set.data = "data/paper";
    set.split = "test";
    set.seed = 9;
    Challenge c;
    c.id = "s-0";
    c.scan = "s";
    c.start = "v1";
    c.target = "teddy bear";
    c.goals = {"v4", "v7"};
    c.multiFloor = true;
    c.startFloor = 1;
    c.goalFloors = {0, 0};
    set.challenges = {c};
    c.id = "s-1";
    c.multiFloor = false;
    c.goalFloors = {1, 1};
    set.challenges.push_back(c);
    const fs::path f = file("c.json");
    writeChallenges(f, set);
    const ChallengeSet back = readChallenges(f);
    EXPECT_EQ(back.data, set.data);
    EXPECT_EQ(back.split, "test");
    EXPECT_EQ(back.seed, 9u);
    ASSERT_EQ(back.challenges.size(), 2u);
    EXPECT_EQ(back.challenges[0].target, "teddy bear");
    EXPECT_EQ(back.challenges[0].goals, set.challenges[0].goals);
    EXPECT_TRUE(back.challenges[0].multiFloor);
    EXPECT_EQ(back.challenges[0].startFloor, 1);
    EXPECT_EQ(back.challenges[1].goalFloors, (std::vector<int>{1, 1}));

    auto expectError = [&](const std::string& text, const std::string& needle) {
        try {
            parseChallenges(text, "bad.json");
            ADD_FAILURE() << "no error for " << text;
        } catch (const DataError& e) {
            EXPECT_EQ(e.path(), "bad.json");
            EXPECT_NE(e.problem().find(needle), std::string::npos) << e.what();
        }
    };
    std::string text = formatChallenges(set);
    expectError(text.substr(0, text.size() / 2), "JSON");
    expectError(R"({"format":"other","version":1,"challenges":[]})", "format");
    const std::string head = R"({"format":"proreff-challenges","version":1,"challenges":[)";
    const std::string good = R"({"id":"a","scan":"s","start":"v0","target":"cup","goals":["v1"]})";
    expectError(head + good + R"(,{"id":"b","scan":"s","start":"v0","target":"cup","goals":[]}]})",
                "challenge 1 (b)");
    expectError(head + good + "," + good + "]}", "repeats");
    expectError(head + R"({"id":"a","scan":"s","start":"v0","goals":["v1"]}]})", "target");
    expectError(head + R"({"id":"a","scan":"s","start":"v0","target":"cup","goals":["v1"],)"
                       R"("goal_floors":[0,1]}]})",
                "goal_floors");
    EXPECT_THROW(readChallenges(file("none.json")), DataError);
    expectError(head + "]}", "holds no challenges");  // an empty file is an error, not 0 rows
}
