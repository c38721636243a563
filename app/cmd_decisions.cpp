// proreff decisions: where the agents' decisions go across floors, from the decision logs of
// `search` run folders (core/search/decision_analysis.h).
#include <fmt/core.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>

#include "app/commands.h"
#include "core/errors.h"
#include "core/io/file_bytes.h"
#include "core/io/output_policy.h"
#include "core/search/agent_params.h"
#include "core/search/benchmark_plan.h"
#include "core/search/decision_analysis.h"
#include "core/search/episode_io.h"

namespace proreff::app {
namespace {

namespace fs = std::filesystem;

struct Options {
    std::vector<fs::path> runs, data;
    fs::path out;
};

/// The floor geometry the run's agents used: "camera_height" and "floor_slack" of its run.json
/// (cmd_search.cpp records them), AgentParams' defaults without one.
std::pair<double, double> floorSettings(const fs::path& run) {
    const AgentParams defaults;
    const fs::path file = (fs::is_directory(run) ? run : run.parent_path()) / "run.json";
    if (!fs::exists(file)) return {defaults.cameraHeight, defaults.floorSlack};
    nlohmann::json j;
    try {
        j = nlohmann::json::parse(readFileBytes(file));
        return {j.value("camera_height", defaults.cameraHeight),
                j.value("floor_slack", defaults.floorSlack)};
    } catch (const nlohmann::json::exception& e) {
        throw DataError(file.string(),
                        std::string("not valid JSON, or camera_height / floor_slack not a "
                                    "number: ") +
                            e.what());
    }
}

/// Adds the episodes of one run folder, whose buildings are in `data`.
void addRun(DecisionAnalysis& analysis, const fs::path& run, const fs::path& data) {
    const auto [cameraHeight, slack] = floorSettings(run);
    std::map<std::string, BuildingFloors> buildings;
    std::set<std::string> seen;
    size_t episodes = 0, duplicates = 0;
    for (const fs::path& file : runEpisodeFiles(run)) {
        // Without the cells: a paper-sized run holds gigabytes of them.
        const EpisodeFile f = readEpisodeFile(file, true, false);
        if (f.badLastLine)
            fmt::print(stderr, "{}: {} (left out; a run still writing, or interrupted)\n",
                       file.string(), f.lastLineProblem);
        for (const Episode& e : f.episodes) {
            // A resumed or sharded run holds each job once; a copy would count twice.
            if (e.agent != "human" && !seen.insert(episodeIdentity(e)).second) {
                ++duplicates;
                continue;
            }
            auto it = buildings.find(e.scan);
            if (it == buildings.end()) {
                try {
                    it = buildings
                             .emplace(e.scan, loadBuildingFloors(data, e.scan, cameraHeight, slack))
                             .first;
                } catch (const UsageError& u) {
                    throw DataError(file.string(),
                                    fmt::format("episode {} / {} plays scan '{}': {} (--data is "
                                                "not the folder this run played on?)",
                                                e.agent, e.challenge, e.scan, u.what()));
                }
            }
            analysis.add(e, it->second, file.string());
            ++episodes;
        }
    }
    if (episodes == 0) throw DataError(run.string(), "holds no episodes: nothing to analyse");
    fmt::print("{}: {} episodes on {}{}\n", run.string(), episodes, data.string(),
               duplicates ? fmt::format(" ({} duplicates left out)", duplicates) : "");
}

void run(const Options& o) {
    if (o.data.size() != 1 && o.data.size() != o.runs.size())
        throw UsageError(fmt::format(
            "--data given {} times for {} runs: give it once (for every run) or once per run, "
            "in the order of the runs",
            o.data.size(), o.runs.size()));
    for (const fs::path& r : o.runs) declareInputTree(r, "the run");
    for (const fs::path& d : o.data) declareInputTree(d, "the data folder");
    claimOutput(o.out, "--out");
    DecisionAnalysis analysis;
    for (size_t i = 0; i < o.runs.size(); ++i)
        addRun(analysis, o.runs[i], o.data[o.data.size() == 1 ? 0 : i]);
    if (analysis.multiFloorMismatches() > 0)
        fmt::print(stderr,
                   "warning: {} episodes' multi_floor flag disagrees with the data's floors (the "
                   "flag is used, as in the SPL tables)\n",
                   analysis.multiFloorMismatches());
    const std::vector<AgentDecisions> rows = analysis.rows();
    const std::string markdown = formatDecisionsMarkdown(rows);
    fmt::print("\n{}", markdown);
    if (!o.out.empty()) {
        writeFileAtomic(o.out / "decisions.md", markdown);
        writeFileAtomic(o.out / "decisions.json", formatDecisionsJson(rows));
        fmt::print("\ndecisions.md and decisions.json in {}\n", o.out.string());
    }
}

void setup(CLI::App& root) {
    auto o = std::make_shared<Options>();
    auto* cmd = root.add_subcommand(
        "decisions",
        "Where the agents' decisions go across floors: modes, levels, goal points and "
        "destinations on and off the target's floor, and the steps to reach it");
    cmd->add_option("runs", o->runs, "Run folders of `search` (or episode files)")->required();
    cmd->add_option("--data", o->data,
                    "Data folder the runs played on (graphs and .house; no feature cloud is "
                    "read): once for every run, or once per run in the runs' order")
        ->required()
        ->expected(1)
        ->allow_extra_args(false)
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
    cmd->add_option("--out", o->out, "Write decisions.md and decisions.json here");
    cmd->callback([o] { run(*o); });
}

}  // namespace
PROREFF_VERB(decisions, setup);
}  // namespace proreff::app
