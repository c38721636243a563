#pragma once
// The paper's tables from episodes. Table I: SR and SPL overall, single-floor and multi-floor
// per agent (paper order, then other names, then "human" as "Human Participants"), and the mean
// row over the agents (humans and the controls proreff-blind / proreff-nofield excluded; the
// controls, at ProReFF's Table I tau, print below a rule after the mean). Table II: ProReFF's SR
// and SPL per tau, when its episodes hold several. Rates are fractions in [0, 1]; NaN where a row
// has no such episode. The result depends only on the set of episodes, not on their order.
#include <filesystem>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/search/bootstrap.h"
#include "core/search/episode.h"

namespace proreff {

struct TableRow {
    std::string agent;     ///< agent name ("mean" for the mean row)
    std::string label;     ///< as printed: "Query Follower (DINO)" ...
    double tau = 0.3;      ///< Table II rows
    bool control = false;  ///< proreff-blind / proreff-nofield: below a rule, not in the mean
    int episodes = 0, single = 0, multi = 0;
    double sr = 0, spl = 0, srSingle = 0, splSingle = 0, srMulti = 0, splMulti = 0;
    /// The second SPL (episode.h's spl_region); NaN when an episode of the row lacks it.
    double splRegion = 0;
    /// 95% bootstrap intervals of SR and SPL over challenges (episodes of one challenge, e.g.
    /// several seeds, count as one resampling unit: their mean). NaN for the mean row.
    Interval srCi, splCi;
};

/// ProReFF minus another row's agent on the challenges both ran: the mean per-challenge SPL
/// difference with its 95% bootstrap interval (positive: ProReFF better).
struct PairedDifference {
    std::string agent, label;
    int challenges = 0;
    double splDifference = 0;
    Interval ci;
};

/// The humans beside one agent on the challenges the humans played and that agent ran (paired).
/// Each figure is a mean over those challenges of per-challenge means (the episodes of one
/// challenge, several participants or seeds, count as one unit), the unit its 95% bootstrap
/// interval resamples (seeded from the agent's name: the same episodes, the same intervals).
/// Figures and intervals are NaN when `challenges` is 0.
struct HumanPaired {
    std::string agent, label;
    bool control = false;  ///< proreff-blind / proreff-nofield
    int challenges = 0;    ///< played by the humans and run by the agent
    double humanSr = std::numeric_limits<double>::quiet_NaN();
    double humanSpl = std::numeric_limits<double>::quiet_NaN();
    double agentSr = std::numeric_limits<double>::quiet_NaN();
    double agentSpl = std::numeric_limits<double>::quiet_NaN();
    Interval humanSrCi, humanSplCi, agentSrCi, agentSplCi;
    /// Human minus agent, per challenge then averaged (positive: the humans better).
    double srDifference = std::numeric_limits<double>::quiet_NaN();
    double splDifference = std::numeric_limits<double>::quiet_NaN();
    Interval srDifferenceCi, splDifferenceCi;
};

struct BenchmarkTables {
    double table1Tau = 0.3;  ///< the tau of ProReFF's Table I row
    std::vector<TableRow> table1;
    TableRow mean;
    std::vector<TableRow> table2;          ///< empty unless ProReFF ran with several tau values
    std::vector<PairedDifference> paired;  ///< one per Table I row other than ProReFF's
    /// One per Table I row other than the humans' (controls included, in Table I's order);
    /// empty when there is no human episode.
    std::vector<HumanPaired> humanPaired;
};

/// The mean success and SPL of one challenge's episodes (several seeds or participants): the unit
/// the intervals resample and the paired figures compare.
struct ChallengeMean {
    double sr = 0, spl = 0;
    bool multiFloor = false;
};

/// Per challenge id, the means of a list's episodes. Sums in the list's order, so bit-identical
/// for the same list.
std::map<std::string, ChallengeMean> byChallenge(const std::vector<const Episode*>& list);

/// `tableTau`: ProReFF's tau for Table I; default 0.3 when present, else the smallest present.
BenchmarkTables computeTables(const std::vector<Episode>& episodes,
                              std::optional<double> tableTau = std::nullopt);

/// The paper's label of an agent name ("qf-dino" -> "Query Follower (DINO)").
std::string agentLabel(const std::string& agent);

/// Markdown: Table I (with the intervals), the paired differences, Table II when present, then
/// the humans beside each agent when there are human episodes. Percentages with one decimal;
/// "-" for NaN.
std::string formatTablesMarkdown(const BenchmarkTables& tables);
/// JSON: {"table1":{"tau","rows":[...],"mean":{...}},"paired_with_proreff":[...],
/// "table2":[...],"human_paired":[...]}; NaN as null, intervals as [lo, hi] or null.
std::string formatTablesJson(const BenchmarkTables& tables);

}  // namespace proreff

namespace proreff {

/// Writes DIR/<stem>.md and DIR/<stem>.json atomically (creating DIR). Throws DataError on
/// failure.
void writeTables(const std::filesystem::path& dir, const BenchmarkTables& tables,
                 const std::string& stem = "table");

}  // namespace proreff
