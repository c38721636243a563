#pragma once
// The protocol sensitivity table (DESIGN.md 1.8: the protocol is a stated choice): one world's
// Table I under several `search --step / --observe / --stop-test` combinations side by side, so a
// reader sees which conclusions survive every reading of the paper. Each combination also states
// its success region's share of a building (goals plus the viewpoints whose spin passes that stop
// test), the benchmark's generosity.
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "core/search/benchmark_table.h"
#include "core/search/challenge.h"
#include "core/search/episode_protocol.h"

namespace proreff {

struct ProtocolRun {
    std::string step, observe, stopTest;  ///< run.json's names ("decision", "path", "patch" ...)
    double tauStop = 0.55;
    /// Mean over the challenges of the success region's share of the building's viewpoints.
    double regionShare = std::numeric_limits<double>::quiet_NaN();
    BenchmarkTables tables;
    std::string label() const { return step + " / " + observe + " / " + stopTest; }
};

/// The mean share of each challenge's building that is its success region under `test` at
/// `tauStop` in `encoder`'s cloud (core/search/success_region.h), over `challenges`. Opens each
/// building once. Throws DataError / UsageError like SearchWorld (a missing cloud names it), and
/// DataError naming the scan when a goal viewpoint is not in its graph.
double meanSuccessShare(const std::filesystem::path& data, const ChallengeSet& challenges,
                        const std::string& encoder, double tauStop, StopTest test);

/// Markdown: per agent (Table I order) its SPL and SR under each combination, the success
/// region's share, ProReFF's SPL rank among the agents (controls and ceilings left out) and
/// ProReFF minus each control and ceiling with its interval. Throws UsageError for no run.
std::string formatProtocolMarkdown(const std::vector<ProtocolRun>& runs);
/// The same as JSON: [{"step", "observe", "stop_test", "tau_stop", "region_share", "table"}].
std::string formatProtocolJson(const std::vector<ProtocolRun>& runs);

}  // namespace proreff
