// The benchmark from the command line on the tiny preset: challenges -> search -> report.
#include <fmt/core.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <nlohmann/json.hpp>
#include <random>
#include <set>
#include <sstream>

#include <fstream>

#include "core/io/file_lock.h"
#include "core/search/challenge_io.h"
#include "core/search/episode.h"
#include "core/search/episode_io.h"
#include "run_cli.h"

using namespace proreff;
using namespace proreff::test;
namespace fs = std::filesystem;

TEST(SearchCli, TinyWorldChallengesSearchReport) {
    TempDir dir("search_cli");
    const fs::path data = dir.path / "data";
    makeTinyWorld(data, dir.path);
    if (HasFatalFailure()) return;
    CliResult r;

    const fs::path challenges = dir.path / "c.json";
    makeTinyChallenges(data, challenges, dir.path);
    if (HasFatalFailure()) return;
    const ChallengeSet set = readChallenges(challenges);
    ASSERT_FALSE(set.challenges.empty());
    EXPECT_EQ(set.challenges.size() % 5, 0u);

    const fs::path runs = dir.path / "runs";
    const std::string search = "search --data " + quoted(data) + " --challenges " +
                               quoted(challenges) + " --agents bfs,qf-dino --seed 3 --out " +
                               quoted(runs);
    r = runCli(search, dir.path);
    ASSERT_EQ(r.exitCode, 0) << r.err << r.out;
    EXPECT_NE(r.out.find("| BFS |"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("Query Follower (DINO)"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("peak RSS"), std::string::npos) << r.out;
    const EpisodeFile episodes = readEpisodeFile(runs / "episodes.jsonl");
    EXPECT_EQ(episodes.episodes.size(), 2 * set.challenges.size());
    const std::string table = slurpFile(runs / "table.md");
    EXPECT_NE(table.find("| BFS |"), std::string::npos) << table;
    EXPECT_TRUE(fs::exists(runs / "table.json"));

    // A second run with the same seed writes the same episodes apart from "timing".
    const auto withoutTiming = [](const fs::path& file) {
        std::vector<std::string> lines;
        std::istringstream in(slurpFile(file));
        for (std::string line; std::getline(in, line);) {
            nlohmann::json j = nlohmann::json::parse(line);
            EXPECT_TRUE(j.contains("timing"));
            j.erase("timing");
            lines.push_back(j.dump());
        }
        std::sort(lines.begin(), lines.end());  // episodes finish in any order
        return lines;
    };
    r = runCli(search.substr(0, search.rfind(quoted(runs))) + quoted(dir.path / "again"), dir.path);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(withoutTiming(dir.path / "again" / "episodes.jsonl"),
              withoutTiming(runs / "episodes.jsonl"));

    // run.json states the protocol. A folder from before those keys resumes with their defaults
    // (the run below); another value is refused before any episode.
    {
        nlohmann::json stored = nlohmann::json::parse(slurpFile(runs / "run.json"));
        EXPECT_EQ(stored.value("step", ""), "decision");
        EXPECT_EQ(stored.value("observe", ""), "path");
        EXPECT_EQ(stored.value("stop_test", ""), "patch");
        for (const char* key : {"step", "observe", "stop_test"}) stored.erase(key);
        std::ofstream(runs / "run.json") << stored.dump(1) << "\n";
        const std::string others[] = {" --step edge", " --observe destination",
                                      " --stop-test image"};
        for (const std::string& other : others) {
            r = runCli(search + other, dir.path);
            EXPECT_EQ(r.exitCode, 1) << other;
            EXPECT_NE(r.err.find("holds a run with another"), std::string::npos) << r.err;
        }
        // A folder of its own runs them all and records them.
        const fs::path protocol = dir.path / "protocol";
        r = runCli(search.substr(0, search.rfind(quoted(runs))) + quoted(protocol) + others[0] +
                       others[1] + others[2],
                   dir.path);
        ASSERT_EQ(r.exitCode, 0) << r.err;
        stored = nlohmann::json::parse(slurpFile(protocol / "run.json"));
        EXPECT_EQ(stored.value("step", ""), "edge");
        EXPECT_EQ(stored.value("observe", ""), "destination");
        EXPECT_EQ(stored.value("stop_test", ""), "image");
        EXPECT_EQ(readEpisodeFile(protocol / "episodes.jsonl").episodes.size(),
                  2 * set.challenges.size());
    }

    // Run again: nothing left to do, the same table.
    r = runCli(search, dir.path);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find(" 0 to run"), std::string::npos) << r.out;
    EXPECT_EQ(slurpFile(runs / "table.md"), table);

    // The report recomputes SPL from the graphs and agrees with the files.
    const fs::path out = dir.path / "report";
    r = runCli("report " + quoted(runs) + " --data " + quoted(data) + " --out " + quoted(out),
               dir.path);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find(": 0 of"), std::string::npos) << r.out;
    EXPECT_EQ(slurpFile(out / "table.md"), table);
    // Blank lines in an episode file are counted aloud.
    {
        const fs::path blank = dir.path / "blank.jsonl";
        const std::string text = slurpFile(runs / "episodes.jsonl");
        std::ofstream(blank) << text.substr(0, text.find('\n') + 1) << "\n\n"
                             << text.substr(text.find('\n') + 1);
        r = runCli("report " + quoted(blank), dir.path);
        ASSERT_EQ(r.exitCode, 0) << r.err;
        EXPECT_NE(r.err.find("blank.jsonl: 2 blank lines skipped"), std::string::npos) << r.err;
    }

    // Killed at 10 random moments: no episode lost or duplicated, the same table at the end.
    {
        const fs::path killed = dir.path / "killed";
        const std::string args =
            search.substr(0, search.rfind(quoted(runs))) + quoted(killed) + " --threads 2";
        std::mt19937 rng(7);
        const auto t0 = std::chrono::steady_clock::now();
        ASSERT_EQ(runCli(search.substr(0, search.rfind(quoted(runs))) + quoted(dir.path / "timed"),
                         dir.path)
                      .exitCode,
                  0);
        const int ms =
            int(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                    .count());
        std::uniform_int_distribution<int> delay(10, std::max(20, ms));
        const int wanted = killSweepCount(10);
        int kills = 0, code = -1;
        for (int attempt = 0; attempt < 4 * wanted && kills < wanted; ++attempt) {
            if (killAfter(spawnCli(args, dir.path), delay(rng), &code)) {
                ++kills;
                continue;
            }
            ASSERT_EQ(code, 0) << slurpFile(dir.path / "spawn_stderr.txt");
            fs::remove_all(killed);  // it finished first: start over for another kill
        }
        EXPECT_EQ(kills, wanted);
        r = runCli(args, dir.path);
        ASSERT_EQ(r.exitCode, 0) << r.err;
        EXPECT_EQ(slurpFile(killed / "table.md"), table);
        const EpisodeFile after = readEpisodeFile(killed / "episodes.jsonl", false);
        std::set<std::string> keys;
        for (const Episode& e : after.episodes)
            EXPECT_TRUE(keys.insert(e.agent + "/" + e.challenge).second) << e.agent << e.challenge;
        EXPECT_EQ(keys.size(), 2 * set.challenges.size());
    }

    // One more seed on a copy of the run: only the new seed's episodes run, the old ones stay.
    const fs::path seeds = dir.path / "seeds";
    fs::copy(runs, seeds, fs::copy_options::recursive);
    const std::string twoSeeds = search.substr(0, search.find(" --seed 3")) + " --seeds 3,4 --out ";
    r = runCli(twoSeeds + quoted(seeds), dir.path);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find(fmt::format("{} done, {} to run", 2 * set.challenges.size(),
                                     2 * set.challenges.size())),
              std::string::npos)
        << r.out;
    const EpisodeFile both = readEpisodeFile(seeds / "episodes.jsonl");
    ASSERT_EQ(both.episodes.size(), 4 * set.challenges.size());
    for (const Episode& e : both.episodes) {
        ASSERT_TRUE(e.runSeed.has_value());
        EXPECT_TRUE(*e.runSeed == 3 || *e.runSeed == 4);
    }
    r = runCli(twoSeeds + quoted(dir.path / "clash") + " --seed 5", dir.path);
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("excludes"), std::string::npos) << r.err;

    // Bad input: a clear error before any episode.
    r = runCli("search --data " + quoted(data) + " --challenges " + quoted(challenges) +
                   " --agents bfs,astar --out " + quoted(dir.path / "bad"),
               dir.path);
    EXPECT_NE(r.exitCode, 0);
    EXPECT_NE(r.err.find("qf-clip"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir.path / "bad" / "episodes.jsonl"));
    r = runCli(search + " --max-steps 7", dir.path);
    EXPECT_NE(r.exitCode, 0);
    EXPECT_NE(r.err.find("max_steps"), std::string::npos) << r.err;

    // A field that does not say it was trained on this world is refused, unless allowed loudly.
    const fs::path field = dir.path / "random.safetensors";
    writeRandomField(field);
    const std::string withField = "search --data " + quoted(data) + " --challenges " +
                                  quoted(challenges) + " --agents proreff --model " +
                                  quoted(field) + " --max-steps 2 --seed 3 --out ";
    r = runCli(withField + quoted(dir.path / "foreign"), dir.path);
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("does not fit"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("--allow-foreign-field"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir.path / "foreign" / "episodes.jsonl"));
    r = runCli(withField + quoted(dir.path / "foreign") + " --allow-foreign-field", dir.path);
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.err.find("WARNING"), std::string::npos) << r.err;
    EXPECT_EQ(readEpisodeFile(dir.path / "foreign" / "episodes.jsonl").episodes.size(),
              set.challenges.size());
    // report: a tau that no ProReFF episode ran at is refused (not an empty ProReFF row), naming
    // the taus that ran.
    r = runCli("report " + quoted(dir.path / "foreign") + " --tau 0.45", dir.path);
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("--tau 0.45: no ProReFF episode ran at it (the runs have 0.3)"),
              std::string::npos)
        << r.err;
    EXPECT_EQ(runCli("report " + quoted(dir.path / "foreign") + " --tau 0.3", dir.path).exitCode,
              0);
    // The folder ran with one field: another one is refused (the tables would mix two fields).
    const fs::path other = dir.path / "other.safetensors";
    writeRandomField(other, 4);
    r = runCli(withField.substr(0, withField.find(quoted(field))) + quoted(other) +
                   withField.substr(withField.find(quoted(field)) + quoted(field).size()) +
                   quoted(dir.path / "foreign") + " --allow-foreign-field",
               dir.path);
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("model_hash"), std::string::npos) << r.err;
    // A folder another search is writing is refused, not written twice.
    {
        const proreff::FileLock held(dir.path / "foreign" / "episodes.jsonl.lock", "test",
                                     "the test");
        r = runCli(withField + quoted(dir.path / "foreign") + " --allow-foreign-field", dir.path);
        EXPECT_EQ(r.exitCode, 1);
        EXPECT_NE(r.err.find("in use by another proreff search"), std::string::npos) << r.err;
        // The shards of a job array share a folder but not a file: another shard runs.
        fs::create_directories(dir.path / "sharded");
        const proreff::FileLock shard0(dir.path / "sharded" / "episodes.shard-0-of-2.jsonl.lock",
                                       "test", "the test");
        r = runCli(withField + quoted(dir.path / "sharded") + " --allow-foreign-field --shard 1/2",
                   dir.path);
        EXPECT_EQ(r.exitCode, 0) << r.err;
    }
    // Agents without a field may join a folder that ran with one.
    r = runCli("search --data " + quoted(data) + " --challenges " + quoted(challenges) +
                   " --agents bfs --max-steps 2 --seed 3 --out " + quoted(dir.path / "foreign"),
               dir.path);
    EXPECT_EQ(r.exitCode, 0) << r.err;
    r = runCli(withField + quoted(dir.path / "foreign") + " --allow-foreign-field", dir.path);
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find(" 0 to run"), std::string::npos) << r.out;
    // run.json records the world's encoder knobs (the sensitivity figure reads them).
    EXPECT_NE(slurpFile(runs / "run.json").find("\"distractor_rate\""), std::string::npos);
}

// The ceilings from the command line: `ceiling` measures the tiny world's train split, search
// runs proreff-empirical (with the table) and proreff-gt beside the no-field control, and
// `report --worlds` pools two run folders with the reachable-gain line and the per-world table.
TEST(SearchCli, CeilingsAndTheManyWorldReport) {
    TempDir dir("search_ceiling");
    const fs::path data = dir.path / "data";
    makeTinyWorld(data, dir.path);
    if (HasFatalFailure()) return;
    const fs::path challenges = dir.path / "c.json";
    makeTinyChallenges(data, challenges, dir.path);
    if (HasFatalFailure()) return;
    const fs::path table = dir.path / "ceiling.safetensors";
    CliResult r = runCli("ceiling --data " + quoted(data) + " --split train --out " + quoted(table),
                         dir.path);
    ASSERT_EQ(r.exitCode, 0) << r.err << r.out;
    EXPECT_NE(r.out.find("pairs per level"), std::string::npos) << r.out;
    ASSERT_TRUE(fs::exists(table));
    // The table may not be written into the data folder.
    r = runCli("ceiling --data " + quoted(data) + " --out " + quoted(data / "c.safetensors"),
               dir.path);
    EXPECT_EQ(r.exitCode, 1);

    const fs::path field = dir.path / "field.safetensors";
    writeRandomField(field);
    const std::string search =
        "search --data " + quoted(data) + " --challenges " + quoted(challenges) +
        " --agents proreff,proreff-nofield,proreff-empirical,proreff-gt --model " + quoted(field) +
        " --allow-foreign-field --empirical " + quoted(table) + " --seed 1 --out ";
    // proreff-empirical without its table is refused before any episode.
    r = runCli("search --data " + quoted(data) + " --challenges " + quoted(challenges) +
                   " --agents proreff-empirical --seed 1 --out " + quoted(dir.path / "none"),
               dir.path);
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("--empirical"), std::string::npos) << r.err;
    for (const char* world : {"w1", "w2"}) {
        r = runCli(search + quoted(dir.path / world / "runs"), dir.path);
        ASSERT_EQ(r.exitCode, 0) << r.err << r.out;
        EXPECT_NE(r.out.find("Ceiling: the train split's empirical field"), std::string::npos)
            << r.out;
        EXPECT_NE(r.out.find("Ceiling: the test building's own field"), std::string::npos);
    }
    const nlohmann::json run =
        nlohmann::json::parse(slurpFile(dir.path / "w1" / "runs" / "run.json"));
    EXPECT_EQ(run.value("empirical_hash", "").size(), 16u);
    const ChallengeSet set = readChallenges(challenges);
    EXPECT_EQ(readEpisodeFile(dir.path / "w1" / "runs" / "episodes.jsonl").episodes.size(),
              4 * set.challenges.size());

    const fs::path pooled = dir.path / "pooled";
    r = runCli("report --worlds " + quoted(dir.path / "w1" / "runs") + " " +
                   quoted(dir.path / "w2" / "runs") + " --out " + quoted(pooled),
               dir.path);
    ASSERT_EQ(r.exitCode, 0) << r.err << r.out;
    const std::string md = slurpFile(pooled / "table.md");
    EXPECT_NE(md.find("Table I over 2 worlds (w1, w2)"), std::string::npos) << md;
    EXPECT_NE(md.find("share of the reachable gain"), std::string::npos) << md;
    EXPECT_NE(md.find("| w2 |"), std::string::npos) << md;
    const nlohmann::json j = nlohmann::json::parse(slurpFile(pooled / "table.json"));
    EXPECT_EQ(j.at("worlds").size(), 2u);
    EXPECT_EQ(j.at("rows").size(), 4u);
    // Two copies of one world: the pooled SPL is that world's.
    const nlohmann::json single =
        nlohmann::json::parse(slurpFile(dir.path / "w1" / "runs" / "table.json"));
    EXPECT_NEAR(j.at("rows")[0].at("spl").at("value").get<double>(),
                single.at("table1").at("rows")[0].at("spl").get<double>(), 1e-9);
    r = runCli("report --worlds " + quoted(dir.path / "w1" / "runs") + " --data " + quoted(data),
               dir.path);
    EXPECT_EQ(r.exitCode, 1);

    // The protocol sensitivity table: w1 (the default protocol) beside another reading.
    r = runCli("search --data " + quoted(data) + " --challenges " + quoted(challenges) +
                   " --agents bfs,proreff-nofield --observe destination --stop-test image "
                   "--seed 1 --out " +
                   quoted(dir.path / "dest"),
               dir.path);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const fs::path sensitivity = dir.path / "sensitivity";
    r = runCli("report --protocols " + quoted(dir.path / "w1" / "runs") + " " +
                   quoted(dir.path / "dest") + " --data " + quoted(data) + " --challenges " +
                   quoted(challenges) + " --out " + quoted(sensitivity),
               dir.path);
    ASSERT_EQ(r.exitCode, 0) << r.err << r.out;
    const std::string protocols = slurpFile(sensitivity / "table.md");
    EXPECT_NE(protocols.find("| decision / path / patch | decision / destination / image |"),
              std::string::npos)
        << protocols;
    EXPECT_NE(protocols.find("success region"), std::string::npos);
    const nlohmann::json pj = nlohmann::json::parse(slurpFile(sensitivity / "table.json"));
    ASSERT_EQ(pj.size(), 2u);
    EXPECT_GT(pj[0].at("region_share").get<double>(), 0.0);
    EXPECT_EQ(pj[1].at("stop_test"), "image");
    // Another challenge file than the runs ran is refused.
    const fs::path other = dir.path / "other.json";
    std::ofstream(other) << slurpFile(challenges) << "\n";
    r = runCli("report --protocols " + quoted(dir.path / "dest") + " --data " + quoted(data) +
                   " --challenges " + quoted(other),
               dir.path);
    EXPECT_EQ(r.exitCode, 1);
}
