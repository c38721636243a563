#pragma once
// Table I over many worlds (DESIGN.md 1.8): each run folder is one world's benchmark; a figure is
// the mean over worlds of the world's mean over challenges (each challenge: the mean of its
// episodes, e.g. several run seeds), and its 95% interval comes from a hierarchical bootstrap:
// resample the worlds with replacement, then within each drawn world its challenges, so the
// interval says how much the figure could move with other worlds as well as other challenges.
// Paired differences (ProReFF minus each agent) resample the per-challenge differences the same
// way. The learned field's share of the reachable gain, (ProReFF - no field) / (empirical - no
// field), uses one draw for all three per replicate. ProReFF-family agents enter at one tau.
#include <optional>
#include <string>
#include <vector>

#include "core/search/bootstrap.h"
#include "core/search/episode.h"

namespace proreff {

/// One world's episodes and its label ("world 3").
struct WorldEpisodes {
    std::string label;
    std::vector<Episode> episodes;
};

/// A figure and its hierarchical 95% interval (NaN when no world has a value).
struct PooledValue {
    double value = std::numeric_limits<double>::quiet_NaN();
    Interval ci;
};

struct PooledRow {
    std::string agent, label;
    bool control = false;  ///< the ProReFF controls and ceilings
    int worlds = 0, challenges = 0, episodes = 0;
    PooledValue sr, spl, splSingle, splMulti;
};

struct PooledDifference {
    std::string agent, label;
    int worlds = 0, challenges = 0;  ///< challenges both ran
    PooledValue spl, splSingle, splMulti;
};

/// One world's ProReFF SPL and its differences to each agent (challenge bootstrap in that world).
struct WorldRow {
    std::string label;
    int challenges = 0, multiFloor = 0;
    PooledValue proreffSpl;
    std::vector<PooledDifference> differences;  ///< in the pooled rows' order
};

struct PooledTables {
    double tau = 0.3;
    std::vector<std::string> worlds;
    std::vector<PooledRow> rows;                ///< paper order, then others
    std::vector<PooledDifference> differences;  ///< ProReFF minus each other row
    std::vector<WorldRow> perWorld;
    /// (ProReFF - no field) / (empirical - no field) and its parts, when all three ran.
    std::optional<PooledValue> reachableShare;
    PooledValue learnedGain, reachableGain;  ///< ProReFF - no field, empirical - no field
};

/// Pools the worlds (at least one). `tau`: the ProReFF family's tau (default 0.3 when present,
/// else the smallest). Deterministic: the same episodes give the same intervals. Throws
/// UsageError for no world, a world without episodes, or two worlds of the same label.
PooledTables poolWorlds(const std::vector<WorldEpisodes>& worlds,
                        std::optional<double> tau = std::nullopt, int resamples = 2000);

/// The hierarchical percentile bootstrap of the mean of means: `values[w]` are world w's
/// per-challenge values (worlds without values are left out). NaN bounds when none remains.
Interval hierarchicalBootstrap(const std::vector<std::vector<double>>& values, uint64_t seed,
                               int resamples = 2000, double level = 0.95);

/// Markdown: the pooled Table I, the paired differences, the reachable-gain line, and the
/// per-world table (ProReFF minus each agent and control in each world).
std::string formatPooledMarkdown(const PooledTables& tables);
/// JSON of the same (NaN as null, intervals as [lo, hi] or null).
std::string formatPooledJson(const PooledTables& tables);

}  // namespace proreff
