#pragma once
// Replaying an episode log (GL-free): a run folder's episodes and the challenges they ran, and
// after the first `steps` decisions of an episode, the viewpoints passed, the distinct ones
// visited, and the cloud points those visits observed. The studio's agents session
// (app/studio/agents_session.h) reads a run with these and scrubs through it without re-running
// an agent.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/search/challenge.h"
#include "core/search/episode.h"
#include "core/search/search_world.h"

namespace proreff {

/// A `proreff search` run folder read for a replay.
struct RunReplay {
    std::vector<Episode> episodes;      ///< every episode of its files, in file order
    std::vector<Challenge> challenges;  ///< one per challenge id, in first-episode order
    /// What was skipped: "FILE: N blank lines skipped", "FILE: PROBLEM (left out; a run still
    /// writing, or interrupted)" for a partial last line.
    std::vector<std::string> notes;
};

/// Reads every episodes*.jsonl of `runs` (sorted: its shards). Throws DataError naming the folder
/// when it is not a folder, holds no episode file or no episode, and as readEpisodeFile for a
/// corrupt line that is not a file's last.
RunReplay readRunReplay(const std::filesystem::path& runs);

/// The challenge an episode ran, as its log records it (id, scan, start, target, goals, floors).
Challenge challengeOfEpisode(const Episode& episode);

/// The agents a replay opens with when none are asked for: "proreff" and its best baseline (of
/// the agents that are neither ProReFF nor one of its controls and ceilings, "proreff-*", the one
/// with the highest mean SPL over the episodes; ties: the first name in order). Without ProReFF in
/// the run: its two agents of highest mean SPL. Fewer when the run has fewer agents.
std::vector<std::string> replayOpeningAgents(const std::vector<Episode>& episodes);

/// Decisions replayable from the log: min(steps, decisions.size()), 0 for negative steps.
int clampSteps(const Episode& episode, int steps);

/// Viewpoints passed after `steps` decisions: the start, then every decision's `passed` (steps is
/// clamped to the decisions logged).
std::vector<std::string> pathPrefix(const Episode& episode, int steps);

/// The distinct viewpoints of pathPrefix() in first-visit order.
std::vector<std::string> visitedPrefix(const Episode& episode, int steps);

/// The latest decision among the first `steps` (nullptr when none).
const StepRecord* lastDecision(const Episode& episode, int steps);

/// The latest decision among the first `steps` that holds a cell score (a ProReFF explore or
/// fallback decision); nullptr when none.
const StepRecord* lastScoredDecision(const Episode& episode, int steps);

/// Graph nodes of viewpoint ids. Throws DataError(episode file, ...) naming an id that is not a
/// viewpoint of the world's graph.
std::vector<int> nodesOf(const SearchWorld& world, const std::vector<std::string>& ids,
                         const std::string& nameForErrors);

/// The observation ranges of `nodes` in `encoder`'s cloud.
std::vector<PointRange> observedRanges(const SearchWorld& world, const std::string& encoder,
                                       const std::vector<int>& nodes);

/// A mask over `points` cloud points: 1 inside any of the ranges (clipped to `points`).
std::vector<uint8_t> rangeMask(const std::vector<PointRange>& ranges, size_t points);

}  // namespace proreff
