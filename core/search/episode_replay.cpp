#include "core/search/episode_replay.h"

#include <algorithm>
#include <map>
#include <set>

#include <fmt/core.h>

#include "core/errors.h"
#include "core/search/episode_io.h"

namespace proreff {

RunReplay readRunReplay(const std::filesystem::path& runs) {
    if (!std::filesystem::is_directory(runs))
        throw DataError(runs.string(), "not a run folder of proreff search");
    std::vector<std::filesystem::path> files;
    for (const auto& e : std::filesystem::directory_iterator(runs)) {
        const std::string n = e.path().filename().string();
        if (e.is_regular_file() && n.starts_with("episodes") && e.path().extension() == ".jsonl")
            files.push_back(e.path());
    }
    std::sort(files.begin(), files.end());
    if (files.empty()) throw DataError(runs.string(), "no episodes*.jsonl in the run folder");
    RunReplay out;
    std::set<std::string> seen;
    for (const auto& file : files) {
        EpisodeFile read = readEpisodeFile(file);
        if (read.blankLines)
            out.notes.push_back(fmt::format("{}: {} blank line{} skipped", file.string(),
                                            read.blankLines, read.blankLines == 1 ? "" : "s"));
        if (read.badLastLine)
            out.notes.push_back(
                fmt::format("{}: {} (left out; a run still writing, or interrupted)", file.string(),
                            read.lastLineProblem));
        for (Episode& e : read.episodes) {
            if (seen.insert(e.challenge).second) out.challenges.push_back(challengeOfEpisode(e));
            out.episodes.push_back(std::move(e));
        }
    }
    if (out.episodes.empty()) throw DataError(runs.string(), "the run has no episodes");
    return out;
}

Challenge challengeOfEpisode(const Episode& episode) {
    Challenge c;
    c.id = episode.challenge;
    c.scan = episode.scan;
    c.start = episode.start;
    c.target = episode.target;
    c.goals = episode.goals;
    c.multiFloor = episode.multiFloor;
    return c;
}

std::vector<std::string> replayOpeningAgents(const std::vector<Episode>& episodes) {
    std::map<std::string, std::pair<double, size_t>> spl;  // agent: (sum, episodes)
    for (const Episode& e : episodes) {
        auto& [sum, n] = spl[e.agent];
        sum += e.spl;
        ++n;
    }
    std::vector<std::pair<double, std::string>> ranked;  // (-mean SPL, name): best first
    for (const auto& [agent, sn] : spl) ranked.push_back({-sn.first / double(sn.second), agent});
    std::sort(ranked.begin(), ranked.end());
    const bool hasProreff = spl.count("proreff") > 0;
    std::vector<std::string> out;
    if (hasProreff) out.push_back("proreff");
    for (const auto& [negMean, agent] : ranked) {
        if (out.size() == 2) break;
        if (agent == "proreff") continue;
        if (hasProreff && agent.rfind("proreff-", 0) == 0) continue;
        out.push_back(agent);
    }
    return out;
}

int clampSteps(const Episode& episode, int steps) {
    return std::clamp(steps, 0, int(episode.decisions.size()));
}

std::vector<std::string> pathPrefix(const Episode& episode, int steps) {
    std::vector<std::string> out;
    if (!episode.start.empty()) out.push_back(episode.start);
    const int n = clampSteps(episode, steps);
    for (int k = 0; k < n; ++k) {
        const auto& passed = episode.decisions[size_t(k)].passed;
        out.insert(out.end(), passed.begin(), passed.end());
    }
    return out;
}

std::vector<std::string> visitedPrefix(const Episode& episode, int steps) {
    std::vector<std::string> out;
    std::set<std::string> seen;
    for (std::string& id : pathPrefix(episode, steps))
        if (seen.insert(id).second) out.push_back(std::move(id));
    return out;
}

const StepRecord* lastDecision(const Episode& episode, int steps) {
    const int n = clampSteps(episode, steps);
    return n > 0 ? &episode.decisions[size_t(n - 1)] : nullptr;
}

const StepRecord* lastScoredDecision(const Episode& episode, int steps) {
    for (int d = clampSteps(episode, steps) - 1; d >= 0; --d) {
        const StepRecord& r = episode.decisions[size_t(d)];
        for (const CellScore& c : r.info.cells)
            if (!c.score.empty()) return &r;
    }
    return nullptr;
}

std::vector<int> nodesOf(const SearchWorld& world, const std::vector<std::string>& ids,
                         const std::string& nameForErrors) {
    std::vector<int> out;
    out.reserve(ids.size());
    for (const std::string& id : ids) {
        const int node = world.graph().nodeOf(id);
        if (node < 0)
            throw DataError(nameForErrors,
                            "viewpoint '" + id + "' is not in the graph of " + world.scan());
        out.push_back(node);
    }
    return out;
}

std::vector<PointRange> observedRanges(const SearchWorld& world, const std::string& encoder,
                                       const std::vector<int>& nodes) {
    std::vector<PointRange> out;
    out.reserve(nodes.size());
    for (int node : nodes) out.push_back(world.observation(encoder, node));
    return out;
}

std::vector<uint8_t> rangeMask(const std::vector<PointRange>& ranges, size_t points) {
    std::vector<uint8_t> mask(points, 0);
    for (const PointRange& r : ranges)
        for (size_t i = r.begin; i < std::min(r.end, points); ++i) mask[i] = 1;
    return mask;
}

}  // namespace proreff
