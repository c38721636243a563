#include "core/search/protocol_table.h"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "core/errors.h"
#include "core/search/search_world.h"
#include "core/search/success_region.h"
#include "core/search/table_format.h"

namespace proreff {

namespace {

const TableRow* rowOf(const BenchmarkTables& t, const std::string& agent) {
    for (const TableRow& r : t.table1)
        if (r.agent == agent) return &r;
    return nullptr;
}

/// 1-based rank of ProReFF's SPL among the non-control agents (ties share the better rank);
/// 0 without a ProReFF row.
int proreffRank(const BenchmarkTables& t) {
    const TableRow* p = rowOf(t, "proreff");
    if (!p) return 0;
    int rank = 1;
    for (const TableRow& r : t.table1)
        if (!r.control && r.agent != "human" && r.agent != "proreff" && r.spl > p->spl) ++rank;
    return rank;
}

int agentCount(const BenchmarkTables& t) {
    return int(std::count_if(t.table1.begin(), t.table1.end(),
                             [](const TableRow& r) { return !r.control && r.agent != "human"; }));
}

}  // namespace

double meanSuccessShare(const std::filesystem::path& data, const ChallengeSet& challenges,
                        const std::string& encoder, double tauStop, StopTest test) {
    std::map<std::string, std::vector<const Challenge*>> byScan;
    for (const Challenge& c : challenges.challenges) byScan[c.scan].push_back(&c);
    SearchWorldOptions options;
    options.encoders = {encoder};
    options.goals = false;
    double sum = 0;
    size_t n = 0;
    for (const auto& [scan, list] : byScan) {
        const SearchWorld world(data, scan, options);
        for (const Challenge* c : list) {
            std::vector<int> goals;
            for (const std::string& g : c->goals) {
                const int node = world.graph().nodeOf(g);
                if (node < 0)
                    throw DataError(scan, "goal viewpoint " + g + " of " + c->id +
                                              " is not in the building's graph");
                goals.push_back(node);
            }
            const std::vector<char> region =
                successRegion(world, c->target, goals, encoder, tauStop, test);
            sum += double(std::count(region.begin(), region.end(), 1)) / double(region.size());
            ++n;
        }
        world.dropResidentPages();
    }
    return n ? sum / double(n) : std::numeric_limits<double>::quiet_NaN();
}

std::string formatProtocolMarkdown(const std::vector<ProtocolRun>& runs) {
    if (runs.empty()) throw UsageError("the protocol table needs at least one run");
    std::vector<std::string> agents;
    std::set<std::string> controls;
    for (const ProtocolRun& run : runs)
        for (const TableRow& r : run.tables.table1) {
            if (r.agent == "human") continue;
            if (std::find(agents.begin(), agents.end(), r.agent) == agents.end())
                agents.push_back(r.agent);
            if (r.control) controls.insert(r.agent);
        }
    // Agents first, then the controls and ceilings, each in Table I order.
    std::stable_partition(agents.begin(), agents.end(),
                          [&](const std::string& a) { return !controls.count(a); });
    std::string out =
        "Table I under each protocol (--step / --observe / --stop-test): SPL (SR) in %, ProReFF "
        "at its Table I tau\n\n| | ";
    std::string rule = "|---|";
    for (const ProtocolRun& run : runs) {
        out += run.label() + " | ";
        rule += "---|";
    }
    out += "\n" + rule + "\n| *success region, % of a building* | ";
    for (const ProtocolRun& run : runs) out += percent(run.regionShare) + " | ";
    out += "\n";
    for (const std::string& agent : agents) {
        out += "| " + agentLabel(agent) + " | ";
        for (const ProtocolRun& run : runs) {
            const TableRow* r = rowOf(run.tables, agent);
            out += r ? fmt::format("{} ({})", percent(r->spl), percent(r->sr)) : std::string("-");
            out += " | ";
        }
        out += "\n";
    }
    out += "| *ProReFF's SPL rank among the agents* | ";
    for (const ProtocolRun& run : runs)
        out += fmt::format("{} of {} | ", proreffRank(run.tables), agentCount(run.tables));
    out += "\n";
    for (const std::string& agent : agents) {
        if (!controls.count(agent)) continue;
        out += "| *ProReFF minus " + agentLabel(agent) + "* | ";
        for (const ProtocolRun& run : runs) {
            std::string cell = "-";
            for (const PairedDifference& p : run.tables.paired)
                if (p.agent == agent && std::isfinite(p.splDifference))
                    cell = signedPoints(p.splDifference) + " " + interval(p.ci);
            out += cell + " | ";
        }
        out += "\n";
    }
    // Every row was written as "| a | b | ": drop the trailing blank.
    std::string tidy;
    for (size_t i = 0; i < out.size(); ++i)
        if (!(out[i] == ' ' && i + 1 < out.size() && out[i + 1] == '\n')) tidy += out[i];
    return tidy;
}

std::string formatProtocolJson(const std::vector<ProtocolRun>& runs) {
    nlohmann::json out = nlohmann::json::array();
    for (const ProtocolRun& run : runs)
        out.push_back(
            {{"step", run.step},
             {"observe", run.observe},
             {"stop_test", run.stopTest},
             {"tau_stop", run.tauStop},
             {"region_share",
              std::isfinite(run.regionShare) ? nlohmann::json(run.regionShare) : nlohmann::json()},
             {"proreff_rank", proreffRank(run.tables)},
             {"table", nlohmann::json::parse(formatTablesJson(run.tables))}});
    return out.dump(1) + "\n";
}

}  // namespace proreff
