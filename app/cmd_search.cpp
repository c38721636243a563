// proreff search: runs agents on a challenge file; writes the episodes (JSON Lines, resumable)
// and the paper's tables.
#include <fmt/core.h>
#include <sys/resource.h>

#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>

#include "app/commands.h"
#include "app/field_fit.h"
#include "app/option_checks.h"
#include "app/run_provenance.h"
#include "core/errors.h"
#include "core/features/synth_random.h"
#include "core/field/field_io.h"
#include "core/io/file_bytes.h"
#include "core/io/file_lock.h"
#include "core/io/output_policy.h"
#include "core/search/agent_factory.h"
#include "core/search/benchmark_run.h"
#include "core/search/benchmark_table.h"
#include "core/search/challenge_io.h"
#include "core/search/episode_protocol.h"
#include "core/synthhouse/synth_encoders.h"
#include "core/synthhouse/world_manifest.h"
#include "core/util/progress.h"

namespace proreff::app {
namespace {

namespace fs = std::filesystem;

struct Options {
    fs::path data, challenges, out;
    std::vector<std::string> agents;
    std::vector<double> taus{0.3};
    std::vector<uint64_t> seeds{0};
    std::string shard = "0/1";
    AgentParams params;
    EpisodeOptions episode;
    /// The protocol's choices by name (episode_protocol.h), into `episode` when the run starts.
    std::string step = protocolName(EpisodeOptions{}.step);
    std::string observe = protocolName(EpisodeOptions{}.observe);
    std::string stopTest = protocolName(EpisodeOptions{}.stopTest);
    int threads = 2;
    bool noCells = false;
    bool allowForeignField = false;
};

/// A field must have been trained on this data's world and encoder (app/field_fit.h).
void checkFieldFits(const Options& o) {
    if (o.params.model.empty()) return;
    app::checkFieldFits(loadField(o.params.model).info, o.params.model, o.data,
                        o.allowForeignField);
}

/// A file's identity in run.json: a hash of its bytes ("" for no file).
std::string fileFingerprint(const std::string& file) {
    if (file.empty()) return "";
    return fmt::format("{:016x}", synth::hashString(readFileBytes(file)));
}

/// What must not change between a run and its resumption (agents, taus and seeds may: finished
/// episodes are kept per (agent, challenge, tau, seed)). The field may be given to a folder that
/// ran without one, never changed.
nlohmann::json settings(const Options& o, const std::string& challengeText) {
    const AgentParams& p = o.params;
    return {{"challenges_hash", challengeHash(challengeText)},
            {"model_hash", fileFingerprint(o.params.model)},
            {"empirical_hash", fileFingerprint(o.params.empiricalTable)},
            {"max_steps", o.episode.maxSteps},
            {"step", o.step},
            {"observe", o.observe},
            {"stop_test", o.stopTest},
            {"tau_stop", o.episode.tauStop},
            {"radii", p.radii},
            {"sphere_offsets", p.sphereOffsets},
            {"clusters", p.clusters},
            {"epsilon", p.epsilon},
            {"cell_size", p.cellSize},
            {"visit_radius", p.visitRadius},
            {"cell_visited_share", p.cellVisitedShare},
            {"voxel", p.voxel},
            {"cow_threshold", p.cowThreshold},
            {"cluster_sample_cap", p.clusterSampleCap},
            {"cluster_iterations", p.clusterIterations},
            {"cluster_tolerance", p.clusterTolerance},
            {"warm_start", p.warmStart},
            {"camera_height", p.cameraHeight},
            {"floor_slack", p.floorSlack}};
}

/// The data a run read must be the data it resumes on: the same world, and the same cloud for
/// every (scan, encoder) both runs read; clouds of agents added later are recorded. True when it
/// recorded one.
bool mergeDataFingerprints(const fs::path& out, nlohmann::json& stored,
                           const nlohmann::json& current) {
    const auto refuse = [&](const std::string& what, const nlohmann::json& was,
                            const nlohmann::json& now) {
        throw UsageError(out.string() + " holds a run on other data (" + what + " was " +
                         was.dump() + ", now " + now.dump() +
                         "): use another --out, or the data folder it ran on");
    };
    if (stored.value("world", nlohmann::json()) != current.at("world"))
        refuse("the world", stored.value("world", nlohmann::json()), current.at("world"));
    bool grown = false;
    const nlohmann::json filled = current.value("encoders", nlohmann::json::object());
    for (const auto& [role, encoder] : filled.items())
        if (!stored["encoders"].contains(role)) {  // informative: the clouds' fingerprints decide
            stored["encoders"][role] = encoder;
            grown = true;
        }
    nlohmann::json& clouds = stored["clouds"];
    for (const auto& [key, fingerprint] : current.at("clouds").items()) {
        if (!clouds.contains(key)) {
            clouds[key] = fingerprint;
            grown = true;
        } else if (clouds[key] != fingerprint) {
            refuse("the cloud " + key, clouds[key], fingerprint);
        }
    }
    return grown;
}

/// A run folder written before a setting existed matches when the setting has its default.
void checkRunSettings(const fs::path& out, const nlohmann::json& current,
                      const nlohmann::json& defaults) {
    const fs::path file = out / "run.json";
    if (fs::exists(file)) {
        nlohmann::json stored;
        try {
            stored = nlohmann::json::parse(readFileBytes(file));
        } catch (const nlohmann::json::exception& e) {
            throw DataError(file.string(), std::string("not valid JSON: ") + e.what());
        }
        bool grown = false;
        for (const auto& [key, value] : current.items()) {
            if (key == "data_fingerprints") {  // a run from before them records them now
                grown |= !stored.contains(key) || mergeDataFingerprints(out, stored[key], value);
                if (!stored.contains(key)) stored[key] = value;
                continue;
            }
            if (!stored.contains(key) && defaults.value(key, nlohmann::json()) == value) continue;
            if (key == "model_hash" || key == "empirical_hash") {
                const nlohmann::json& was = stored.contains(key) ? stored[key] : nlohmann::json("");
                if (!was.is_string())
                    throw DataError(file.string(), "\"" + key + "\" is not a string");
                if (value.get<std::string>().empty()) continue;  // agents without a field
                if (was.get<std::string>().empty()) {            // the first field given
                    stored[key] = value;
                    grown = true;
                    continue;
                }
            }
            if (stored.value(key, nlohmann::json()) != value)
                throw UsageError(out.string() + " holds a run with another " + key + " (" +
                                 stored.value(key, nlohmann::json()).dump() + ", now " +
                                 value.dump() + "): use another --out or the same settings");
        }
        if (grown) writeFileAtomic(file, stored.dump(1) + "\n");
        return;
    }
    writeFileAtomic(file, current.dump(1) + "\n");
}

long peakRssKiB() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return usage.ru_maxrss;
}

/// What the per-option validators cannot see: options that must agree with one another.
void checkConsistency(const Options& o) {
    const AgentParams& p = o.params;
    requireAscending("--radii", p.radii);
    requireAtLeastOption("--sphere-offsets", p.sphereOffsets, "--clusters", p.clusters,
                         "each level's predictions are clustered into K");
    requireAtLeastOption("--cluster-sample-cap", static_cast<long long>(p.clusterSampleCap),
                         "--clusters", p.clusters, "a cell's subsample is clustered into K");
}

void run(const Options& o) {
    const auto started = std::chrono::steady_clock::now();
    declareInputTree(o.data, "the data folder");
    declareInputFile(o.challenges, "the challenge file");
    declareInputFile(o.params.model, "the model");
    declareInputFile(o.params.empiricalTable, "the empirical ceiling's table");
    claimOutput(o.out, "--out");
    checkConsistency(o);
    checkFieldFits(o);
    const auto [shardIndex, shardCount] = parseShard(o.shard);
    const std::string challengeText = readFileBytes(o.challenges);
    BenchmarkConfig config;
    config.data = o.data;
    config.challenges = parseChallenges(challengeText, o.challenges.string());
    config.agents = o.agents;
    config.taus = o.taus;
    config.params = o.params;
    config.seeds = o.seeds;
    // Episodes in parallel: each agent's own inner parallelism would oversubscribe the cores.
    if (o.threads > 1) config.params.threads = 1;
    config.episode = o.episode;
    config.episode.step = parseProtocol<StepCount>(o.step);
    config.episode.observe = parseProtocol<ObserveRule>(o.observe);
    config.episode.stopTest = parseProtocol<StopTest>(o.stopTest);
    config.episode.recordCells = !o.noCells;
    config.shardIndex = shardIndex;
    config.shardCount = shardCount;
    config.threads = o.threads;
    const Benchmark benchmark(std::move(config));

    fs::create_directories(o.out);
    // The world's encoder knobs: a run folder is one world (and the sensitivity figure reads them).
    nlohmann::json current = settings(o, challengeText),
                   defaults = settings(Options{}, challengeText);
    current["encoder_knobs"] = nlohmann::json::parse(encoderKnobsJson(worldEncoderKnobs(o.data)));
    defaults["encoder_knobs"] = nlohmann::json::parse(encoderKnobsJson(SynthEncoderKnobs{}));
    {
        std::set<std::string> scans, encoders{o.episode.stopEncoder};
        for (const Challenge& c : benchmark.config().challenges.challenges) scans.insert(c.scan);
        for (const std::string& a : benchmark.config().agents)
            for (const std::string& e : agentEncoders(a)) encoders.insert(e);
        current["data_fingerprints"] = dataFingerprints(o.data, {scans.begin(), scans.end()},
                                                        {encoders.begin(), encoders.end()});
    }
    checkRunSettings(o.out, current, defaults);
    const std::string stem =
        shardCount > 1 ? fmt::format("shard-{}-of-{}", shardIndex, shardCount) : "";
    const fs::path file = o.out / (stem.empty() ? "episodes.jsonl" : "episodes." + stem + ".jsonl");
    // One writer per episode file (the shards of a job array share the folder, not the file).
    const FileLock lock(file.string() + ".lock", file.string(), "another proreff search");
    const EpisodeFile previous = resumeEpisodeFile(file, false);
    if (previous.badLastLine)
        fmt::print(stderr, "{}: {}: cut off (an interrupted write); that episode runs again\n",
                   file.string(), previous.lastLineProblem);
    std::set<std::string> done;
    for (const Episode& e : benchmark.select(previous.episodes)) done.insert(benchmark.jobKeyOf(e));
    const size_t todo = benchmark.jobs().size() - done.size();
    fmt::print(
        "{} episodes ({} agents x {} challenges{}), {} done, {} to run -> {} ({} in "
        "parallel, {} agent threads each)\n",
        benchmark.jobs().size(), benchmark.config().agents.size(),
        benchmark.config().challenges.challenges.size(),
        shardCount > 1 ? fmt::format(", shard {}/{}", shardIndex, shardCount) : "", done.size(),
        todo, file.string(), o.threads,
        benchmark.config().params.threads > 0 ? std::to_string(benchmark.config().params.threads)
                                              : std::string("all"));
    std::fflush(stdout);

    if (todo > 0) {
        EpisodeLog log(file);
        ProgressBar bar("search", todo, "episodes");
        size_t successes = 0, finished = 0;
        benchmark.run(done, log, [&](const Episode& e) {
            successes += e.success;
            ++finished;
            bar.advance(1, fmt::format("SR {:.1f}%", 100.0 * successes / finished));
        });
        bar.finish();
    }

    const std::vector<Episode> episodes = benchmark.select(readEpisodeFile(file, false).episodes);
    const BenchmarkTables tables = computeTables(episodes, primaryTau(benchmark.config().taus));
    writeTables(o.out, tables, stem.empty() ? "table" : "table." + stem);
    fmt::print("\n{}\n", formatTablesMarkdown(tables));
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    fmt::print("wall time {:.1f} s, peak RSS {:.1f} MiB; tables in {}\n", wall,
               peakRssKiB() / 1024.0, o.out.string());
}

void setup(CLI::App& root) {
    auto o = std::make_shared<Options>();
    auto* cmd =
        root.add_subcommand("search", "Run agents on challenges; write episodes and tables");
    cmd->add_option("--data", o->data, "Data folder (Matterport3D layout)")->required();
    cmd->add_option("--challenges", o->challenges, "Challenge file (proreff challenges)")
        ->required();
    addChoice(*cmd, "--agents", o->agents, knownAgentNames(),
              "Comma-separated: random,bfs,dfs,cow,qf-clip,qf-dino,proreff; the controls "
              "proreff-blind, proreff-nofield; the ceilings proreff-empirical, proreff-gt")
        ->required()
        ->delimiter(',');
    cmd->add_option("--model", o->params.model, "Trained field (.safetensors), for proreff");
    cmd->add_option("--empirical", o->params.empiricalTable,
                    "The empirical ceiling's table (proreff ceiling), for proreff-empirical");
    cmd->add_flag("--allow-foreign-field", o->allowForeignField,
                  "Run a field trained on another world or encoder (warns; refused otherwise)");
    cmd->add_option("--out", o->out, "Run folder (episodes, tables)")->required();
    auto* seeds = addSeed(*cmd, "--seeds", o->seeds,
                          "Run seeds, comma-separated (e.g. 1,2,3): every episode once per "
                          "seed; tables pool them per challenge")
                      ->delimiter(',')
                      ->capture_default_str();
    addSeed(*cmd, "--seed", o->seeds, "One run seed (the same as --seeds N)")
        ->expected(1)
        ->excludes(seeds);
    addInt(*cmd, "--max-steps", o->episode.maxSteps, 1, 1000000, "Decisions per episode (T)")
        ->capture_default_str();
    addReal(*cmd, "--tau-stop", o->episode.tauStop, 0, 1, true, true,
            "Similarity of a successful observation")
        ->capture_default_str();
    addChoice(*cmd, "--step", o->step, protocolNames<StepCount>(),
              "What --max-steps counts: decision (one per decision) or edge (one per graph edge "
              "moved; a move is cut when the budget runs out)")
        ->capture_default_str();
    addChoice(*cmd, "--observe", o->observe, protocolNames<ObserveRule>(),
              "Which viewpoints a move observes and tests: path (every one passed) or "
              "destination (only the one decided)")
        ->capture_default_str();
    addChoice(*cmd, "--stop-test", o->stopTest, protocolNames<StopTest>(),
              "Similarity stop test: patch (best patch of the spin) or image (best rig image's "
              "mean embedding); also the success region's")
        ->capture_default_str();
    addReal(*cmd, "--tau", o->taus, 0, 1, true, true,
            "ProReFF's exploit threshold; several (0.2,0.25,0.3,0.35) give Table II")
        ->delimiter(',')
        ->capture_default_str();
    cmd->add_option("--shard", o->shard, "Run the I-th of N disjoint parts (0-based)")
        ->capture_default_str();
    addInt(*cmd, "--threads", o->threads, 1, kMaxThreads, "Episodes in parallel")
        ->capture_default_str();
    addReal(*cmd, "--radii", o->params.radii, 0, 1000, true, false,
            "Context levels: field query sphere radii, m")
        ->delimiter(',')
        ->capture_default_str();
    addInt(*cmd, "--sphere-offsets", o->params.sphereOffsets, 1, 1000000,
           "Offsets sampled per sphere")
        ->capture_default_str();
    addInt(*cmd, "--clusters", o->params.clusters, 1, 100000, "K for predictions and cells")
        ->capture_default_str();
    addReal(*cmd, "--epsilon", o->params.epsilon, 0, 1000, false, false,
            "Running-best tolerance across levels")
        ->capture_default_str();
    addReal(*cmd, "--cell-size", o->params.cellSize, 0, 1000, true, false,
            "Semantic map cell side, m")
        ->capture_default_str();
    addReal(*cmd, "--visit-radius", o->params.visitRadius, 0, 1000, false, false,
            "Points this close to a visited viewpoint are visited, m")
        ->capture_default_str();
    addReal(*cmd, "--cell-visited-share", o->params.cellVisitedShare, 0, 1, true, false,
            "A cell is visited at this share of visited points")
        ->capture_default_str();
    addReal(*cmd, "--voxel", o->params.voxel, 0, 1000, false, false,
            "Semantic map voxel merge size, m (0 = keep all)")
        ->capture_default_str();
    addReal(*cmd, "--cow-threshold", o->params.cowThreshold, -1, 1, false, false,
            "CLIP on Wheels: go to a frontier point above this similarity")
        ->capture_default_str();
    addInt(*cmd, "--cluster-sample-cap", o->params.clusterSampleCap, 1, kMaxCount,
           "K-means subsample cap per cell / prediction set")
        ->capture_default_str();
    addInt(*cmd, "--cluster-iterations", o->params.clusterIterations, 1, 1000000,
           "K-means iteration cap per cell / prediction set")
        ->capture_default_str();
    addReal(*cmd, "--cluster-tolerance", o->params.clusterTolerance, 0, 1, false, false,
            "K-means stops when at most this share of points move")
        ->capture_default_str();
    addBool(*cmd, "--warm-start", o->params.warmStart,
            "Recluster a changed cell from its last centroids (true/false)")
        ->capture_default_str();
    addReal(*cmd, "--camera-height", o->params.cameraHeight, 0, 1000, false, false,
            "Camera above its floor, m (floor z = median camera z - it)")
        ->capture_default_str();
    addReal(*cmd, "--floor-slack", o->params.floorSlack, 0, 1000, false, false,
            "Points this far below a floor's ground are on it, m")
        ->capture_default_str();
    cmd->add_flag("--no-cells", o->noCells, "Leave the cell scores out of the episode log");
    cmd->callback([o] { run(*o); });
}

}  // namespace
PROREFF_VERB(search, setup);
}  // namespace proreff::app
