// proreff report: merges episode files (run folders, shards, human sessions) into the tables.
#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <set>

#include <nlohmann/json.hpp>
#include "app/commands.h"
#include "app/option_checks.h"
#include "app/run_provenance.h"
#include "core/errors.h"
#include "core/io/file_bytes.h"
#include "core/io/output_policy.h"
#include "core/search/benchmark_plan.h"
#include "core/search/benchmark_table.h"
#include "core/search/challenge_io.h"
#include "core/search/episode_io.h"
#include "core/search/episode_metrics.h"
#include "core/search/human_summary.h"
#include "core/search/protocol_table.h"
#include "core/search/simulator.h"
#include "core/search/world_pool.h"
#include "core/world/connectivity.h"
#include "core/world/data_folder.h"

namespace proreff::app {
namespace {

namespace fs = std::filesystem;

struct Options {
    std::vector<fs::path> runs;
    fs::path out, data;
    double tau = NAN;
    bool worlds = false;
    bool protocols = false;
    fs::path challenges;
};

bool near(double a, double b) {
    if (!std::isfinite(a) || !std::isfinite(b)) return std::isinf(a) == std::isinf(b);
    return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(b));
}

void recompute(std::vector<Episode>& episodes, const fs::path& data) {
    const DataFolder folder = openDataFolder(data);
    std::map<std::string, std::unique_ptr<NavGraph>> graphs;
    size_t mismatches = 0;
    for (Episode& e : episodes) {
        auto& graph = graphs[e.scan];
        if (!graph) {
            requireScan(folder, e.scan);
            graph = std::make_unique<NavGraph>(readConnectivity(connectivityPath(data, e.scan)));
        }
        const EpisodeMetrics m = recomputeMetrics(*graph, e);
        if (!near(m.pathLength, e.pathLength) || !near(m.spl, e.spl) ||
            (!std::isnan(e.shortest) && !near(m.shortest, e.shortest))) {
            if (mismatches++ < 5)
                fmt::print(stderr,
                           "mismatch {} / {}: path length {} (graph {}), shortest {} (graph {}), "
                           "SPL {} (graph {})\n",
                           e.agent, e.challenge, e.pathLength, m.pathLength, e.shortest, m.shortest,
                           e.spl, m.spl);
        }
        e.pathLength = m.pathLength;
        e.shortest = m.shortest;
        e.spl = m.spl;
        // The region's distance needs the world's stop test, so it is the file's; the path is
        // the graph's.
        if (std::isfinite(e.shortestRegion))
            e.splRegion = successWeightedPathLength(e.success, e.shortestRegion, m.pathLength);
    }
    fmt::print(
        "SPL recomputed from the graphs of {}: {} of {} episodes disagree with their "
        "files{}\n",
        data.string(), mismatches, episodes.size(),
        mismatches ? " (the tables use the graph's values)" : "");
}

/// Every episode file must come from one challenge file (their run.json / .run.json say which):
/// merging two would pair episodes of different challenges that share an id.
void requireOneChallengeFile(const std::vector<fs::path>& runs) {
    std::vector<fs::path> files;
    for (const fs::path& r : runs)
        for (const fs::path& f : runEpisodeFiles(r)) files.push_back(f);
    const std::vector<RecordedHash> hashes = recordedChallengeHashes(files);
    for (const RecordedHash& h : hashes)
        if (h.hash != hashes.front().hash)
            throw UsageError(fmt::format(
                "{} and {} record different challenge files (challenges_hash {} and {}): report "
                "them separately",
                hashes.front().file.string(), h.file.string(), hashes.front().hash, h.hash));
}

/// The episodes of `runs` (one challenge file), duplicates left out, with what was odd said.
std::vector<Episode> readRuns(const std::vector<fs::path>& runs) {
    requireOneChallengeFile(runs);
    std::vector<Episode> episodes;
    std::set<std::string> seen;
    size_t duplicates = 0, files = 0;
    for (const fs::path& r : runs)
        for (const fs::path& file : runEpisodeFiles(r)) {
            ++files;
            EpisodeFile f = readEpisodeFile(file, false);
            if (f.badLastLine)
                fmt::print(stderr, "{}: {} (left out; a run still writing, or interrupted)\n",
                           file.string(), f.lastLineProblem);
            if (f.blankLines)
                fmt::print(stderr, "{}: {} blank line{} skipped\n", file.string(), f.blankLines,
                           f.blankLines == 1 ? "" : "s");
            if (f.episodes.empty())
                fmt::print(stderr, "{}: holds no episodes (a shard not run yet?)\n", file.string());
            for (Episode& e : f.episodes) {
                // Humans may play a challenge more than once (other participants).
                if (e.agent != "human" && !seen.insert(episodeIdentity(e)).second) {
                    ++duplicates;
                    continue;
                }
                episodes.push_back(std::move(e));
            }
        }
    if (episodes.empty())
        throw DataError(runs.front().string(),
                        fmt::format("no episodes in the {} episode file{} given: nothing to report",
                                    files, files == 1 ? "" : "s"));
    fmt::print("{} episodes from {} files{}\n", episodes.size(), files,
               duplicates ? fmt::format(" ({} duplicates left out)", duplicates) : "");
    return episodes;
}

/// ProReFF's Table I tau: --tau, or the tables' default when not given.
std::optional<double> tableTau(const Options& o) {
    return std::isnan(o.tau) ? std::nullopt : std::optional<double>(o.tau);
}

/// Prints the markdown and, with an --out folder, writes it as table.md beside table.json.
void printTables(const fs::path& out, const std::string& markdown, const std::string& json) {
    fmt::print("\n{}", markdown);
    if (out.empty()) return;
    fs::create_directories(out);
    writeFileAtomic(out / "table.md", markdown);
    writeFileAtomic(out / "table.json", json);
    fmt::print("\ntables in {}\n", out.string());
}

/// A world's label: its run folder's name, or its parent's when the folder is called "runs".
std::string worldLabel(const fs::path& run) {
    fs::path p = run.lexically_normal();
    if (p.filename().empty()) p = p.parent_path();
    if (p.filename() == "runs" && p.has_parent_path()) p = p.parent_path();
    return p.filename().string();
}

/// report --worlds: each run folder one world, pooled with the hierarchical bootstrap.
void runWorlds(const Options& o) {
    if (!o.data.empty())
        throw UsageError(
            "--data recomputes one data folder's graphs; with --worlds, report each "
            "world with its --data first");
    std::vector<WorldEpisodes> worlds;
    for (const fs::path& r : o.runs) {
        fmt::print("{}: ", r.string());
        worlds.push_back({worldLabel(r), readRuns({r})});
    }
    const PooledTables tables = poolWorlds(worlds, tableTau(o));
    printTables(o.out, formatPooledMarkdown(tables), formatPooledJson(tables));
}

/// A run folder's run.json (an empty object when it has none).
nlohmann::json runSettings(const fs::path& run) {
    const fs::path file = (fs::is_directory(run) ? run : run.parent_path()) / "run.json";
    if (!fs::exists(file)) return nlohmann::json::object();
    try {
        return nlohmann::json::parse(readFileBytes(file));
    } catch (const nlohmann::json::exception& e) {
        throw DataError(file.string(), std::string("not valid JSON: ") + e.what());
    }
}

/// report --protocols: each run folder one protocol of the same world and challenges.
void runProtocols(const Options& o) {
    if (o.challenges.empty() != o.data.empty())
        throw UsageError(
            "--protocols takes --data and --challenges together (for the success "
            "region) or neither");
    std::optional<ChallengeSet> challenges;
    std::string challengeText;
    if (!o.challenges.empty()) {
        declareInputFile(o.challenges, "the challenge file");
        challengeText = readFileBytes(o.challenges);
        challenges = parseChallenges(challengeText, o.challenges.string());
    }
    std::vector<ProtocolRun> runs;
    std::map<std::pair<std::string, double>, double> regionShares;
    const EpisodeOptions defaults;
    for (const fs::path& r : o.runs) {
        fmt::print("{}: ", r.string());
        const nlohmann::json settings = runSettings(r);
        if (challenges && settings.contains("challenges_hash") &&
            settings["challenges_hash"] != challengeHash(challengeText))
            throw UsageError(r.string() + " ran other challenges than " + o.challenges.string());
        ProtocolRun run;
        run.step = settings.value("step", protocolName(defaults.step));
        run.observe = settings.value("observe", protocolName(defaults.observe));
        run.stopTest = settings.value("stop_test", protocolName(defaults.stopTest));
        run.tauStop = settings.value("tau_stop", defaults.tauStop);
        std::vector<Episode> episodes = readRuns({r});
        if (!o.data.empty()) {
            recompute(episodes, o.data);
            // The region depends on the stop test and tau_stop only: once per pair.
            const auto key = std::make_pair(run.stopTest, run.tauStop);
            if (!regionShares.count(key))
                regionShares[key] =
                    meanSuccessShare(o.data, *challenges, defaults.stopEncoder, run.tauStop,
                                     parseProtocol<StopTest>(run.stopTest));
            run.regionShare = regionShares.at(key);
        }
        run.tables = computeTables(episodes, tableTau(o));
        runs.push_back(std::move(run));
    }
    printTables(o.out, formatProtocolMarkdown(runs), formatProtocolJson(runs));
}

void run(const Options& o) {
    for (const fs::path& r : o.runs) declareInputTree(r, "the run");
    declareInputTree(o.data, "the data folder");
    claimOutput(o.out, "--out");
    if (o.worlds && o.protocols) throw UsageError("--worlds and --protocols exclude each other");
    if (o.worlds) return runWorlds(o);
    if (o.protocols) return runProtocols(o);
    if (!o.challenges.empty()) throw UsageError("--challenges goes with --protocols");
    std::vector<Episode> episodes = readRuns(o.runs);
    if (!std::isnan(o.tau)) {
        std::set<double> taus;
        for (const Episode& e : episodes)
            if (e.agent == "proreff") taus.insert(e.tau);
        if (!taus.empty() && std::none_of(taus.begin(), taus.end(),
                                          [&](double t) { return std::abs(t - o.tau) < 1e-9; })) {
            std::string have;
            for (double t : taus) have += (have.empty() ? "" : ", ") + fmt::format("{}", t);
            throw UsageError(fmt::format(
                "--tau {}: no ProReFF episode ran at it (the runs have {})", o.tau, have));
        }
    }
    if (!o.data.empty()) recompute(episodes, o.data);
    const BenchmarkTables tables = computeTables(episodes, tableTau(o));
    fmt::print("\n{}", formatTablesMarkdown(tables));
    const std::string humans = formatParticipantsMarkdown(summariseParticipants(episodes));
    if (!humans.empty()) fmt::print("\n{}", humans);
    if (!o.out.empty()) {
        writeTables(o.out, tables);
        if (!humans.empty()) writeFileAtomic(o.out / "humans.md", humans);
        fmt::print("\ntables in {}\n", o.out.string());
    }
}

void setup(CLI::App& root) {
    auto o = std::make_shared<Options>();
    auto* cmd = root.add_subcommand("report", "Merge episode files and print the tables");
    cmd->add_option("runs", o->runs, "Run folders or episode files (shards, human sessions)")
        ->required();
    cmd->add_option("--out", o->out, "Write table.md and table.json here");
    cmd->add_option("--data", o->data, "Recompute path lengths and SPL from this data's graphs");
    addReal(*cmd, "--tau", o->tau, 0, 1, true, true,
            "ProReFF's tau for Table I (default 0.3 when present)");
    cmd->add_flag("--worlds", o->worlds,
                  "Each run folder is one world: pool them (hierarchical bootstrap over worlds, "
                  "then challenges) and add the per-world table");
    cmd->add_flag("--protocols", o->protocols,
                  "Each run folder is one protocol (search --step/--observe/--stop-test) of the "
                  "same world and challenges: the sensitivity table");
    cmd->add_option("--challenges", o->challenges,
                    "With --protocols and --data: the challenge file, for the success region");
    cmd->callback([o] { run(*o); });
}

}  // namespace
PROREFF_VERB(report, setup);
}  // namespace proreff::app
