// The benchmark: jobs and shards, tables, runs that resume after a truncated file or are merged
// from shards giving the same tables, episodes stepped alone (as the studio does) that decide as
// the benchmark's, challenge making, and bad input found before any episode.
#include <gtest/gtest.h>

#include <map>

#include <nlohmann/json.hpp>

#include "core/search/success_region.h"

#include <algorithm>
#include <fstream>
#include <random>
#include <set>

#include "core/errors.h"
#include "core/io/file_bytes.h"
#include "core/search/benchmark_plan.h"
#include "core/search/benchmark_run.h"
#include "core/search/benchmark_table.h"
#include "core/search/challenge_check.h"
#include "core/search/challenge_io.h"
#include "core/search/make_challenges.h"
#include "core/search/search_episode.h"
#include "search_test_world.h"

using namespace proreff;
using namespace proreff::test;
namespace fs = std::filesystem;

namespace {

Episode episode(const std::string& agent, const std::string& challenge, bool success, double spl,
                bool multi, double tau = 0.3) {
    Episode e;
    e.agent = agent;
    e.challenge = challenge;
    e.success = success;
    e.spl = spl;
    e.splRegion = spl / 2;
    e.multiFloor = multi;
    e.tau = tau;
    return e;
}

/// Two buildings of two floors (z = 0 and 3), joined by a stair viewpoint, with objects of seven
/// categories (one only in building "b1").
void writeTwoBuildings(const fs::path& root) {
    for (const std::string scan : {"b0", "b1"}) {
        SearchTestWorld w(root, scan);
        for (int i = 0; i < 6; ++i) w.addViewpoint(2.0 * i, 0, 0);       // v0..v5 ground floor
        w.addViewpoint(11, 1, 1.5);                                      // v6 stairs
        for (int i = 0; i < 5; ++i) w.addViewpoint(10 - 2.0 * i, 2, 3);  // v7..v11 upstairs
        for (int i = 0; i < 5; ++i) w.link(i, i + 1);
        w.link(5, 6);
        w.link(6, 7);
        for (int i = 7; i < 11; ++i) w.link(i, i + 1);
        w.addObject("kettle", {0.5, 0.5, 0.9}, 0);
        w.addObject("bed", {10, 2.5, 3.5}, 1);
        w.addObject("cup", {4.2, 0.4, 0.9}, 0);
        w.addObject("towel", {6, 2.5, 3.9}, 1);
        w.addObject("remote", {8.1, 0, 0.5}, 0);
        w.addObject("pillow", {2, 2.4, 3.6}, 1);
        if (scan == "b1") w.addObject("teddy bear", {10, -0.5, 0.4}, 0);
        w.addPoint(3, {6.2f, 0.3f, 1.0f}, 0.45f, "kettle");
        w.write();
    }
    writeScanList(scanListPath(root), {"b0", "b1"});
    writeScanList(splitListPath(root, "test"), {"b0", "b1"});
}

class BenchmarkTest : public ::testing::Test {
  protected:
    void SetUp() override {
        root_ = dir_.path() / "data";
        writeTwoBuildings(root_);
    }
    BenchmarkConfig config(std::vector<std::string> agents) const {
        BenchmarkConfig c;
        c.data = root_;
        ChallengeOptions o;
        o.perBuilding = 3;
        o.seed = 4;
        c.challenges = makeChallenges(root_, "test", o);
        c.agents = std::move(agents);
        c.threads = 2;
        c.episode.seed = 5;
        return c;
    }
    static std::string tableOf(const Benchmark& b, const fs::path& file) {
        return formatTablesMarkdown(computeTables(b.select(readEpisodeFile(file).episodes)));
    }
    TempDir dir_;
    fs::path root_;
};

}  // namespace

TEST(BenchmarkPlan, ShardsAreDisjointAndCoverEveryJob) {
    ChallengeSet set;
    for (int i = 0; i < 7; ++i) {
        Challenge c;
        c.id = "c" + std::to_string(i);
        set.challenges.push_back(c);
    }
    const std::vector<std::string> agents{"bfs", "proreff"};
    const std::vector<double> taus{0.2, 0.3};
    const std::vector<uint64_t> seeds{1, 2};
    const auto all = planJobs(set, agents, taus, seeds);
    EXPECT_EQ(all.size(), 7u * 3u * 2u);  // bfs once, proreff per tau; each per seed
    for (const BenchmarkJob& j : all) {
        if (j.agent == "bfs") {
            EXPECT_EQ(j.tau, 0.3);
        }
    }
    std::multiset<std::string> keys;
    for (int s = 0; s < 3; ++s)
        for (const BenchmarkJob& j : planJobs(set, agents, taus, seeds, s, 3)) {
            EXPECT_EQ(int(j.challenge % 3), s);
            keys.insert(jobKey(j.agent, set.challenges[j.challenge].id, j.tau, j.seed));
        }
    EXPECT_EQ(keys.size(), all.size());
    EXPECT_EQ(std::set<std::string>(keys.begin(), keys.end()).size(), all.size());
    EXPECT_EQ(parseShard("2/5"), std::make_pair(2, 5));
    for (const char* bad : {"5/5", "-1/3", "1", "a/b", "1/0", "1/2x"})
        EXPECT_THROW(parseShard(bad), UsageError) << bad;
    EXPECT_EQ(primaryTau({0.2, 0.35}), 0.2);
    EXPECT_EQ(primaryTau({0.2, 0.3}), 0.3);
    EXPECT_EQ(jobKey("bfs", "c", 0.2, 1), jobKey("bfs", "c", 0.3, 1));
    EXPECT_NE(jobKey("proreff", "c", 0.2, 1), jobKey("proreff", "c", 0.3, 1));
    EXPECT_NE(jobKey("bfs", "c", 0.3, 1), jobKey("bfs", "c", 0.3, 2));
}

TEST(BenchmarkTable, RatesPerFloorTypeMeanRowHumansAndTauTable) {
    std::vector<Episode> e = {
        episode("bfs", "a", true, 0.5, false),         episode("bfs", "b", false, 0, true),
        episode("qf-dino", "a", true, 1.0, false),     episode("qf-dino", "b", true, 0.25, true),
        episode("proreff", "a", true, 0.8, false),     episode("proreff", "b", false, 0, true),
        episode("proreff", "a", false, 0, false, 0.2), episode("human", "a", true, 0.9, false),
        episode("human", "a", false, 0, false)};
    const BenchmarkTables t = computeTables(e);
    EXPECT_EQ(t.table1Tau, 0.3);
    ASSERT_EQ(t.table1.size(), 4u);
    EXPECT_EQ(t.table1[0].agent, "bfs");
    EXPECT_EQ(t.table1[1].agent, "qf-dino");
    EXPECT_EQ(t.table1[2].agent, "proreff");
    EXPECT_EQ(t.table1[3].label, "Human Participants");
    {  // The humans' row comes before the controls' heading, never under it.
        std::vector<Episode> withControl = e;
        withControl.push_back(episode("proreff-nofield", "a", true, 0.7, false));
        const std::string md = formatTablesMarkdown(computeTables(withControl));
        const size_t humans = md.find("| Human Participants |"), rule = md.find("*controls");
        ASSERT_NE(humans, std::string::npos) << md;
        ASSERT_NE(rule, std::string::npos) << md;
        EXPECT_LT(humans, rule) << md;
        const size_t eol = md.find('\n', rule), bol = md.rfind('\n', rule);
        const std::string ruleRow = md.substr(bol + 1, eol - bol - 1);
        EXPECT_EQ(std::count(ruleRow.begin(), ruleRow.end(), '|'), 12) << "11 columns: " << ruleRow;
    }
    const TableRow& qf = t.table1[1];
    EXPECT_DOUBLE_EQ(qf.sr, 1.0);
    EXPECT_DOUBLE_EQ(qf.spl, 0.625);
    EXPECT_DOUBLE_EQ(qf.splSingle, 1.0);
    EXPECT_DOUBLE_EQ(qf.splMulti, 0.25);
    EXPECT_DOUBLE_EQ(qf.splRegion, 0.625 / 2);
    EXPECT_EQ(t.table1[2].episodes, 2);  // the tau = 0.3 episodes only
    EXPECT_DOUBLE_EQ(t.table1[3].sr, 0.5);
    EXPECT_DOUBLE_EQ(t.mean.sr, (0.5 + 1.0 + 0.5) / 3);  // humans not in the mean
    EXPECT_DOUBLE_EQ(t.mean.splMulti, (0 + 0.25 + 0) / 3);
    ASSERT_EQ(t.table2.size(), 2u);
    EXPECT_EQ(t.table2[0].tau, 0.2);
    EXPECT_DOUBLE_EQ(t.table2[0].sr, 0.0);
    EXPECT_DOUBLE_EQ(t.table2[1].sr, 0.5);
    // Intervals over challenges, and ProReFF paired with each row on the challenges both ran.
    EXPECT_GE(qf.splCi.lo, 0.25);
    EXPECT_LE(qf.splCi.hi, 1.0);
    EXPECT_LT(qf.splCi.lo, qf.splCi.hi);
    EXPECT_TRUE(std::isnan(t.mean.splCi.lo));
    ASSERT_EQ(t.paired.size(), 3u);  // bfs, qf-dino, human
    EXPECT_EQ(t.paired[1].agent, "qf-dino");
    EXPECT_EQ(t.paired[1].challenges, 2);
    EXPECT_DOUBLE_EQ(t.paired[1].splDifference, ((0.8 - 1.0) + (0.0 - 0.25)) / 2);
    EXPECT_LE(t.paired[1].ci.lo, t.paired[1].splDifference);
    EXPECT_GE(t.paired[1].ci.hi, t.paired[1].splDifference);
    EXPECT_EQ(t.paired[2].challenges, 1);  // the humans ran challenge a only (twice: one unit)
    EXPECT_DOUBLE_EQ(t.paired[2].splDifference, 0.8 - 0.45);
    const std::string md = formatTablesMarkdown(t);
    EXPECT_NE(md.find("| Query Follower (DINO) | 100.0 | 62.5 |"), std::string::npos) << md;
    EXPECT_NE(md.find("ProReFF minus each agent"), std::string::npos) << md;
    EXPECT_NE(md.find("| Query Follower (DINO) | 2 | -22.5 |"), std::string::npos) << md;
    EXPECT_NE(formatTablesJson(t).find("\"spl_ci95\""), std::string::npos);
    EXPECT_NE(md.find("SPL (region)"), std::string::npos) << md;
    EXPECT_DOUBLE_EQ(
        nlohmann::json::parse(formatTablesJson(t))["table1"]["rows"][1]["spl_region"].get<double>(),
        0.3125);
    // Episodes from files without the second SPL leave it out of the row, not as a zero.
    std::vector<Episode> old = e;
    old[2].splRegion = std::nan("");
    EXPECT_TRUE(std::isnan(computeTables(old).table1[1].splRegion));
    EXPECT_TRUE(std::isnan(computeTables(old).mean.splRegion));  // not a mean of other agents
    EXPECT_DOUBLE_EQ(t.mean.splRegion, t.mean.spl / 2);
    EXPECT_NE(formatTablesJson(t).find("\"paired_with_proreff\""), std::string::npos);
    EXPECT_NE(md.find("Table II"), std::string::npos);
    EXPECT_NE(formatTablesJson(t).find("\"sr_multi_floor\""), std::string::npos);
    // Order does not matter.
    std::mt19937 rng(3);
    std::shuffle(e.begin(), e.end(), rng);
    EXPECT_EQ(formatTablesMarkdown(computeTables(e)), md);
    EXPECT_EQ(computeTables(e, 0.2).table1[2].episodes, 1);
}

TEST_F(BenchmarkTest, ChallengesAreValidDiverseAndSeeded) {
    ChallengeOptions o;
    o.seed = 4;
    const ChallengeSet set = makeChallenges(root_, "test", o);
    ASSERT_EQ(set.challenges.size(), 10u);
    EXPECT_EQ(set.split, "test");
    int multi = 0;
    for (const std::string scan : {"b0", "b1"}) {
        const SearchWorld world(root_, scan);
        std::set<std::string> targets;
        for (const Challenge& c : set.challenges) {
            if (c.scan != scan) continue;
            targets.insert(c.target);
            // The start is outside the success region: its spin fails the stop test.
            const int s = world.graph().nodeOf(c.start);
            EXPECT_LE(
                observationBest(world, "synth-dino", world.similarities("synth-dino", c.target), s),
                o.tauStop)
                << c.id;
            const std::vector<char> region = successRegion(
                world, c.target, world.goalNodes().at(c.target), "synth-dino", o.tauStop);
            EXPECT_DOUBLE_EQ(c.successShare, double(std::count(region.begin(), region.end(), 1)) /
                                                 double(world.graph().nodeCount()))
                << c.id;
            EXPECT_FALSE(region[size_t(s)]) << c.id;
            const auto& goals = world.goalNodes().at(c.target);
            ASSERT_EQ(c.goals.size(), goals.size());
            const int start = world.graph().nodeOf(c.start);
            ASSERT_GE(start, 0);
            double nearest = INFINITY;
            for (size_t k = 0; k < goals.size(); ++k) {
                EXPECT_EQ(c.goals[k], world.graph().id(goals[k]));
                EXPECT_EQ(c.goalFloors[k], world.floors()[size_t(goals[k])]);
                EXPECT_NE(goals[k], start);
                nearest = std::min(nearest, world.graph().distance(start, goals[k]));
            }
            EXPECT_TRUE(std::isfinite(nearest));
            EXPECT_EQ(c.startFloor, world.floors()[size_t(start)]);
            const bool multiFloor = std::find(c.goalFloors.begin(), c.goalFloors.end(),
                                              c.startFloor) == c.goalFloors.end();
            EXPECT_EQ(c.multiFloor, multiFloor) << c.id;
            multi += c.multiFloor;
        }
        EXPECT_EQ(targets.size(), 5u) << scan;  // distinct within a building
    }
    EXPECT_GE(multi, 2);
    EXPECT_EQ(formatChallenges(makeChallenges(root_, "test", o)), formatChallenges(set));
    o.seed = 5;
    EXPECT_NE(formatChallenges(makeChallenges(root_, "test", o)), formatChallenges(set));
    EXPECT_THROW(makeChallenges(root_, "nope", o), UsageError);
    // More than the buildings can give: every (start, target) pair at most once, unique ids.
    o.perBuilding = 100000;
    const ChallengeSet many = makeChallenges(root_, "test", o);
    std::set<std::string> pairs, ids;
    for (const Challenge& c : many.challenges) {
        EXPECT_TRUE(pairs.insert(c.scan + "/" + c.start + "/" + c.target).second) << c.id;
        EXPECT_TRUE(ids.insert(c.id).second) << c.id;
    }
    EXPECT_GT(many.challenges.size(), set.challenges.size());
}

TEST_F(BenchmarkTest, ThreadsResumeAndShardsGiveTheSameTables) {
    const BenchmarkConfig base = config({"bfs", "qf-dino", "random", "cow"});
    const Benchmark one(base);
    ASSERT_EQ(one.jobs().size(), 6u * 4u);
    const fs::path full = dir_.path() / "full.jsonl";
    {
        EpisodeLog log(full);
        size_t calls = 0;
        one.run({}, log, [&](const Episode&) { ++calls; });
        EXPECT_EQ(calls, one.jobs().size());
    }
    const std::string table = tableOf(one, full);
    EXPECT_EQ(readEpisodeFile(full).episodes.size(), one.jobs().size());

    BenchmarkConfig single = base;
    single.threads = 1;
    const Benchmark serial(single);
    const fs::path serialFile = dir_.path() / "serial.jsonl";
    {
        EpisodeLog log(serialFile);
        serial.run({}, log);
    }
    EXPECT_EQ(tableOf(serial, serialFile), table);

    // Killed in the middle of writing an episode: resume re-runs it and the rest.
    const fs::path cut = dir_.path() / "cut.jsonl";
    const std::string bytes = readFileBytes(full);
    size_t end = 0;
    for (int lines = 0; lines < 9; ++lines) end = bytes.find('\n', end) + 1;
    std::ofstream(cut, std::ios::binary) << bytes.substr(0, end + 40);
    const EpisodeFile before = resumeEpisodeFile(cut);
    EXPECT_TRUE(before.badLastLine);
    std::set<std::string> done;
    for (const Episode& e : one.select(before.episodes)) done.insert(one.jobKeyOf(e));
    EXPECT_EQ(done.size(), 9u);
    size_t rerun = 0;
    {
        EpisodeLog log(cut);
        one.run(done, log, [&](const Episode&) { ++rerun; });
    }
    EXPECT_EQ(rerun, one.jobs().size() - 9);
    EXPECT_EQ(tableOf(one, cut), table);

    // Two shards, merged.
    std::vector<Episode> merged;
    for (int s = 0; s < 2; ++s) {
        BenchmarkConfig sc = base;
        sc.shardIndex = s;
        sc.shardCount = 2;
        const Benchmark shard(sc);
        const fs::path f = dir_.path() / ("shard" + std::to_string(s) + ".jsonl");
        {
            EpisodeLog log(f);
            shard.run({}, log);
        }
        for (Episode& e : readEpisodeFile(f).episodes) merged.push_back(std::move(e));
    }
    EXPECT_EQ(merged.size(), one.jobs().size());
    EXPECT_EQ(formatTablesMarkdown(computeTables(merged)), table);
}

// The studio steps its live agents through SearchEpisode one decision at a time; the benchmark
// runs the same factory's episodes: with the run's seed and tau they decide the same.
TEST_F(BenchmarkTest, EpisodesSteppedAloneDecideAsTheBenchmarksWithTheirSeedAndTau) {
    BenchmarkConfig c = config({"random", "qf-dino"});
    c.seeds = {3, 8};
    const Benchmark b(c);
    const fs::path file = dir_.path() / "episodes.jsonl";
    {
        EpisodeLog log(file);
        b.run({}, log);
    }
    const std::vector<Episode> logged = readEpisodeFile(file).episodes;
    ASSERT_EQ(logged.size(), b.jobs().size());
    std::map<std::pair<std::string, std::string>, std::set<std::vector<std::string>>> paths;
    for (const Episode& e : logged) {
        ASSERT_TRUE(e.runSeed.has_value());
        const Challenge* ch = nullptr;
        for (const Challenge& x : c.challenges.challenges)
            if (x.id == e.challenge) ch = &x;
        ASSERT_NE(ch, nullptr);
        SearchEpisode alone(b.world(ch->scan), *ch, {e.agent, e.tau, *e.runSeed}, c.params,
                            c.episode);
        while (!alone.done()) alone.step();
        const Episode mine = alone.episode();
        EXPECT_EQ(mine.path, e.path) << e.agent << " " << e.challenge << " seed " << *e.runSeed;
        EXPECT_EQ(mine.seed, e.seed);
        EXPECT_EQ(mine.runSeed, e.runSeed);
        EXPECT_DOUBLE_EQ(mine.tau, e.tau);
        EXPECT_EQ(mine.success, e.success);
        EXPECT_EQ(mine.stopReason, e.stopReason);
        ASSERT_EQ(mine.decisions.size(), e.decisions.size());
        for (size_t k = 0; k < e.decisions.size(); ++k)
            EXPECT_EQ(mine.decisions[k].to, e.decisions[k].to);
        paths[{e.agent, e.challenge}].insert(e.path);
    }
    // The seed matters: some random episode goes elsewhere with the other run seed.
    size_t differ = 0;
    for (const auto& [key, set] : paths) differ += key.first == "random" && set.size() > 1;
    EXPECT_GE(differ, 1u);

    // A tau the spec carries is the episode's; an unknown agent is refused as createAgent does.
    const Challenge& first = c.challenges.challenges.front();
    const SearchEpisode tau(b.world(first.scan), first, {"random", 0.45, 3}, c.params, c.episode);
    EXPECT_DOUBLE_EQ(tau.episode().tau, 0.45);
    EXPECT_EQ(tau.episode().runSeed, std::optional<uint64_t>(3));
    EXPECT_THROW(SearchEpisode(b.world(first.scan), first, {"nobody", 0.3, 3}, c.params),
                 UsageError);
}

TEST_F(BenchmarkTest, SeedsRunEveryJobOncePerSeedAndTablesPoolThemPerChallenge) {
    BenchmarkConfig c = config({"random", "bfs"});
    c.seeds = {1, 2};
    const Benchmark two(c);
    ASSERT_EQ(two.jobs().size(), 6u * 2u * 2u);
    const fs::path file = dir_.path() / "seeds.jsonl";
    {
        EpisodeLog log(file);
        two.run({}, log);
    }
    const std::vector<Episode> episodes = readEpisodeFile(file).episodes;
    ASSERT_EQ(two.select(episodes).size(), two.jobs().size());
    std::map<std::string, std::set<std::vector<std::string>>> randomPaths;  // challenge -> paths
    for (const Episode& e : episodes) {
        ASSERT_TRUE(e.runSeed.has_value());
        EXPECT_TRUE(*e.runSeed == 1 || *e.runSeed == 2);
        if (e.agent == "random") randomPaths[e.challenge].insert(e.path);
    }
    size_t differ = 0;  // the random walk depends on the seed
    for (const auto& [challenge, paths] : randomPaths) differ += paths.size() > 1;
    EXPECT_GT(differ, 0u);
    // A file written before run seeds were recorded: the seed is recovered from the episode's
    // own; an episode of another seed belongs to no job.
    Episode legacy = episodes.front();
    legacy.runSeed.reset();
    EXPECT_EQ(two.jobKeyOf(legacy), two.jobKeyOf(episodes.front()));
    BenchmarkConfig other = c;
    other.seeds = {7};
    EXPECT_EQ(Benchmark(other).jobKeyOf(legacy), "");
    // Resuming with one more seed runs only the new seed's jobs.
    BenchmarkConfig three = c;
    three.seeds = {1, 2, 3};
    const Benchmark more(three);
    std::set<std::string> done;
    for (const Episode& e : more.select(episodes)) done.insert(more.jobKeyOf(e));
    EXPECT_EQ(done.size(), two.jobs().size());
    EXPECT_EQ(more.jobs().size() - done.size(), 6u * 2u);
    // Tables: every episode counts, the intervals resample challenges.
    const BenchmarkTables t = computeTables(episodes);
    ASSERT_FALSE(t.table1.empty());
    EXPECT_EQ(t.table1[0].episodes, 12);
}

TEST_F(BenchmarkTest, BadInputIsFoundBeforeAnyEpisode) {
    auto expectUsage = [&](BenchmarkConfig c, const std::string& needle) {
        try {
            Benchmark b(std::move(c));
            ADD_FAILURE() << "no error; wanted " << needle;
        } catch (const UsageError& e) {
            EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
        }
    };
    expectUsage(config({"bfs", "astar"}), "qf-dino");  // lists the known names
    BenchmarkConfig c = config({"bfs"});
    c.challenges.challenges[1].scan = "elsewhere";
    expectUsage(c, "elsewhere");
    c = config({"bfs"});
    c.challenges.challenges[0].start = "v99";
    expectUsage(c, "v99");
    c = config({"bfs"});
    c.challenges.challenges[0].goals.push_back("v42");
    expectUsage(c, "v42");
    c = config({"bfs"});
    c.challenges.challenges[0].target = "piano";
    expectUsage(c, "piano");
    // Metadata that disagrees with the world: a start that is a goal, floors, multi_floor.
    c = config({"bfs"});
    c.challenges.challenges[0].goals.push_back(c.challenges.challenges[0].start);
    c.challenges.challenges[0].goalFloors.push_back(c.challenges.challenges[0].startFloor);
    expectUsage(c, "is one of its goals");
    c = config({"bfs"});
    c.challenges.challenges[0].startFloor += 1;
    expectUsage(c, "the file says");
    c = config({"bfs"});
    c.challenges.challenges[0].multiFloor = !c.challenges.challenges[0].multiFloor;
    expectUsage(c, "multi_floor");
    c = config({"bfs"});
    c.challenges.challenges[0].goalFloors[0] += 7;
    expectUsage(c, "the file says");
    // The same check for the tools that play or export a file without running agents.
    c = config({"bfs"});
    EXPECT_NO_THROW(checkChallenges(root_, c.challenges));
    c.challenges.challenges[1].startFloor += 1;
    EXPECT_THROW(checkChallenges(root_, c.challenges), UsageError);
    c.challenges.challenges[1].floorsRecorded = false;  // an older file without floors
    EXPECT_NO_THROW(checkChallenges(root_, c.challenges));
    c.challenges.challenges[0].scan = "elsewhere";
    EXPECT_THROW(checkChallenges(root_, c.challenges), UsageError);
    EXPECT_ANY_THROW(Benchmark(config({"proreff"})));  // no model given
    // A goal that cannot see its target: v5 lies ~9.5 m from b0's only kettle.
    c = config({"bfs"});
    Challenge& far = c.challenges.challenges[0];
    far.scan = "b0";
    far.target = "kettle";
    far.start = "v9";
    far.goals = {"v1", "v5"};
    far.floorsRecorded = false;
    expectUsage(c, "goal 'v5' is 9.");
    try {
        checkChallenges(root_, c.challenges);
        ADD_FAILURE() << "the far goal passed checkChallenges";
    } catch (const UsageError& e) {
        EXPECT_NE(std::string(e.what()).find("from the nearest kettle"), std::string::npos)
            << e.what();
    }
    far.goals = {"v0", "v1"};
    EXPECT_NO_THROW(checkChallenges(root_, c.challenges));
}

TEST(Bootstrap, PercentileIntervalOfTheMean) {
    EXPECT_TRUE(std::isnan(bootstrapMean({}, 1).lo));
    const Interval one = bootstrapMean({0.4}, 1);
    EXPECT_DOUBLE_EQ(one.lo, 0.4);
    EXPECT_DOUBLE_EQ(one.hi, 0.4);
    std::vector<double> v;
    for (int i = 0; i < 40; ++i) v.push_back(i % 2 ? 1.0 : 0.0);  // mean 0.5
    const Interval a = bootstrapMean(v, 7), b = bootstrapMean(v, 7);
    EXPECT_EQ(a.lo, b.lo);
    EXPECT_EQ(a.hi, b.hi);
    EXPECT_LT(a.lo, 0.5);
    EXPECT_GT(a.hi, 0.5);
    // About 1.96 standard errors each side: se = 0.5 / sqrt(40) = 0.079.
    EXPECT_NEAR(a.hi - a.lo, 2 * 1.96 * 0.079, 0.06);
    v.resize(10);  // fewer challenges, a wider interval
    const Interval w = bootstrapMean(v, 7);
    EXPECT_GT(w.hi - w.lo, a.hi - a.lo);
}
