// proreff human-export: a human participant's session file to episodes (agent "human"), which
// `proreff report` scores on the "Human Participants" row.
#include <fmt/core.h>

#include <filesystem>
#include <map>
#include <memory>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "app/commands.h"
#include "app/option_checks.h"
#include "app/run_provenance.h"
#include "core/io/file_bytes.h"
#include "core/io/output_policy.h"
#include "core/search/challenge_check.h"
#include "core/search/challenge_io.h"
#include "core/search/episode_io.h"
#include "core/search/human_export.h"
#include "core/search/search_world.h"
#include "core/world/data_folder.h"

namespace proreff::app {
namespace {

namespace fs = std::filesystem;

struct Options {
    fs::path session, data, challenges, out;
    EpisodeOptions episode;
};

void run(const Options& o) {
    declareInputTree(o.data, "the data folder");
    declareInputFile(o.session, "the session");
    declareInputFile(o.challenges, "the challenge file");
    claimOutput(o.out, "--out");
    claimOutput(exportRunFile(o.out), "--out (its .run.json)");
    const std::string challengeBytes = readFileBytes(o.challenges);
    const ChallengeSet set = parseChallenges(challengeBytes, o.challenges.string());
    checkChallenges(o.data, set);
    std::map<std::string, std::unique_ptr<SearchWorld>> worlds;
    SearchWorldOptions worldOptions;
    worldOptions.encoders = {o.episode.stopEncoder};
    worldOptions.goals = false;
    const WorldLoader loader = [&](const std::string& scan) -> const SearchWorld& {
        auto& w = worlds[scan];
        if (!w) w = std::make_unique<SearchWorld>(o.data, scan, worldOptions);
        return *w;
    };
    const HumanSessionFile file = readHumanSession(o.session);
    if (file.actions.empty())
        throw DataError(o.session.string(),
                        "holds no actions (an empty session): nothing to export");
    if (file.badLastLine)
        fmt::print(stderr, "{}: {}: a partial last action, left out\n", o.session.string(),
                   file.lastLineProblem);
    const std::vector<Episode> episodes =
        exportEpisodes(file.actions, set, loader, o.session.string(), o.episode);
    std::string lines;  // one atomic write: a failure (disk full) keeps the old file
    int successes = 0;
    for (const Episode& e : episodes) {
        lines += formatEpisode(e) + "\n";
        successes += e.success;
    }
    writeFileAtomic(o.out, lines);
    // Which challenge file the episodes were played on: `report` refuses to mix files.
    const nlohmann::json provenance = {{"challenges_hash", challengeHash(challengeBytes)},
                                       {"challenges", o.challenges.filename().string()},
                                       {"session", o.session.filename().string()}};
    writeFileAtomic(exportRunFile(o.out), provenance.dump(1) + "\n");
    fmt::print("{} episodes ({} successful) -> {}\n", episodes.size(), successes, o.out.string());
}

void setup(CLI::App& root) {
    auto o = std::make_shared<Options>();
    auto* cmd = root.add_subcommand("human-export",
                                    "Export a human-baseline session to episodes (JSON Lines)");
    cmd->add_option("session", o->session, "Session file (proreff view --human)")
        ->required()
        ->check(CLI::ExistingFile);
    cmd->add_option("--data", o->data, "Data folder (Matterport3D layout)")->required();
    cmd->add_option("--challenges", o->challenges, "Challenge file the session was assigned from")
        ->required();
    cmd->add_option("--out", o->out, "Episodes file to write (replaced)")->required();
    addInt(*cmd, "--max-steps", o->episode.maxSteps, 1, 1000000, "Decisions per episode (T)")
        ->capture_default_str();
    addReal(*cmd, "--tau-stop", o->episode.tauStop, 0, 1, true, true,
            "Similarity of a successful observation")
        ->capture_default_str();
    cmd->callback([o] { run(*o); });
}

}  // namespace
PROREFF_VERB(human_export, setup);
}  // namespace proreff::app
