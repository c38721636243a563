#include "core/search/benchmark_table.h"
#include "core/util/rng.h"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <tuple>

#include "core/io/file_bytes.h"
#include "core/search/agent_factory.h"
#include "core/search/benchmark_plan.h"
#include "core/search/table_format.h"

namespace proreff {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kTauMatch = 1e-9;

bool sameTau(double a, double b) {
    return std::abs(a - b) <= kTauMatch;
}

/// Episodes in a canonical order, so sums are bit-identical whatever order they came in.
std::vector<const Episode*> canonical(const std::vector<Episode>& episodes) {
    std::vector<const Episode*> out;
    for (const Episode& e : episodes) out.push_back(&e);
    std::sort(out.begin(), out.end(), [](const Episode* a, const Episode* b) {
        return std::tie(a->agent, a->challenge, a->tau, a->spl, a->success, a->steps, a->start) <
               std::tie(b->agent, b->challenge, b->tau, b->spl, b->success, b->steps, b->start);
    });
    return out;
}

/// The mean of `values`; NaN when empty.
double meanOfValues(const std::vector<double>& values) {
    double sum = 0;
    for (double v : values) sum += v;
    return values.empty() ? kNaN : sum / double(values.size());
}

TableRow summarise(const std::string& agent, const std::vector<const Episode*>& list) {
    TableRow r;
    r.agent = agent;
    r.label = agentLabel(agent);
    double sr[3] = {0, 0, 0}, spl[3] = {0, 0, 0}, splRegion = 0;
    int withRegion = 0;
    for (const Episode* e : list) {
        if (!std::isnan(e->splRegion)) splRegion += e->splRegion, ++withRegion;
        const int k = e->multiFloor ? 2 : 1;
        for (int i : {0, k}) {
            sr[i] += e->success ? 1.0 : 0.0;
            spl[i] += e->spl;
        }
        ++(e->multiFloor ? r.multi : r.single);
    }
    r.episodes = int(list.size());
    auto rate = [](double sum, int n) { return n > 0 ? sum / n : kNaN; };
    r.sr = rate(sr[0], r.episodes);
    r.spl = rate(spl[0], r.episodes);
    r.srSingle = rate(sr[1], r.single);
    r.splSingle = rate(spl[1], r.single);
    r.srMulti = rate(sr[2], r.multi);
    r.splMulti = rate(spl[2], r.multi);
    r.splRegion = withRegion == r.episodes ? rate(splRegion, withRegion) : kNaN;
    // One resampling unit per challenge: the mean over its episodes (several seeds).
    std::vector<double> srs, spls;
    for (const auto& [c, m] : byChallenge(list)) {
        srs.push_back(m.sr);
        spls.push_back(m.spl);
    }
    const uint64_t seed = hashText(agent);
    r.srCi = bootstrapMean(srs, seed);
    r.splCi = bootstrapMean(spls, seed + 1);
    return r;
}

double meanOf(const std::vector<TableRow>& rows, double TableRow::*field) {
    double sum = 0;
    int n = 0;
    for (const TableRow& r : rows)
        if (std::isfinite(r.*field)) sum += r.*field, ++n;
    return n > 0 ? sum / n : kNaN;
}

std::string markdownRow(const TableRow& r, const std::string& first) {
    return fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", first,
                       percent(r.sr), percent(r.spl), percent(r.srSingle), percent(r.splSingle),
                       percent(r.srMulti), percent(r.splMulti), r.episodes, interval(r.srCi),
                       interval(r.splCi), percent(r.splRegion));
}

nlohmann::json intervalJson(const Interval& i) {
    if (!std::isfinite(i.lo)) return nullptr;
    return {i.lo, i.hi};
}

/// A number, or null for NaN.
nlohmann::json num(double v) {
    return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
}

nlohmann::json rowJson(const TableRow& r) {
    return {{"agent", r.agent},
            {"label", r.label},
            {"tau", r.tau},
            {"control", r.control},
            {"episodes", r.episodes},
            {"single_floor_episodes", r.single},
            {"multi_floor_episodes", r.multi},
            {"sr", num(r.sr)},
            {"spl", num(r.spl)},
            {"sr_single_floor", num(r.srSingle)},
            {"spl_single_floor", num(r.splSingle)},
            {"sr_multi_floor", num(r.srMulti)},
            {"sr_ci95", intervalJson(r.srCi)},
            {"spl_ci95", intervalJson(r.splCi)},
            {"spl_multi_floor", num(r.splMulti)},
            {"spl_region", num(r.splRegion)}};
}

}  // namespace

std::map<std::string, ChallengeMean> byChallenge(const std::vector<const Episode*>& list) {
    std::map<std::string, std::pair<ChallengeMean, int>> sums;
    for (const Episode* e : list) {
        auto& [m, n] = sums[e->challenge];
        m.sr += e->success ? 1.0 : 0.0;
        m.spl += e->spl;
        m.multiFloor = e->multiFloor;
        ++n;
    }
    std::map<std::string, ChallengeMean> out;
    for (const auto& [c, s] : sums)
        out[c] = {s.first.sr / s.second, s.first.spl / s.second, s.first.multiFloor};
    return out;
}

std::string agentLabel(const std::string& agent) {
    static const std::map<std::string, std::string> labels = {
        {"random", "Random"},
        {"bfs", "BFS"},
        {"dfs", "DFS"},
        {"cow", "CLIP on Wheels"},
        {"qf-clip", "Query Follower (CLIP)"},
        {"qf-dino", "Query Follower (DINO)"},
        {"proreff", "ProReFF"},
        {"proreff-blind", "ProReFF, query-blind field"},
        {"proreff-nofield", "ProReFF planner, no field"},
        {"proreff-empirical", "Ceiling: the train split's empirical field"},
        {"proreff-gt", "Ceiling: the test building's own field (cheating)"},
        {"human", "Human Participants"},
        {"mean", "Mean"}};
    const auto it = labels.find(agent);
    return it == labels.end() ? agent : it->second;
}

BenchmarkTables computeTables(const std::vector<Episode>& episodes,
                              std::optional<double> tableTau) {
    const std::vector<const Episode*> all = canonical(episodes);
    BenchmarkTables t;
    std::set<double> taus;
    for (const Episode* e : all)
        if (e->agent == "proreff") taus.insert(e->tau);
    if (tableTau) {
        t.table1Tau = *tableTau;
    } else if (!taus.empty()) {
        t.table1Tau = *taus.begin();
        for (double tau : taus)
            if (sameTau(tau, 0.3)) t.table1Tau = tau;
    }

    std::map<std::string, std::vector<const Episode*>> byAgent;
    for (const Episode* e : all)
        if (!agentUsesTau(e->agent) || sameTau(e->tau, t.table1Tau)) byAgent[e->agent].push_back(e);
    std::vector<std::string> order = knownAgentNames();
    for (const auto& [agent, list] : byAgent)
        if (agent != "human" && std::find(order.begin(), order.end(), agent) == order.end())
            order.push_back(agent);
    order.push_back("human");
    std::vector<TableRow> agents;
    for (const std::string& agent : order) {
        const auto it = byAgent.find(agent);
        if (it == byAgent.end()) continue;
        TableRow row = summarise(agent, it->second);
        if (agentUsesTau(agent)) row.tau = t.table1Tau;
        row.control = agentUsesTau(agent) && agent != "proreff";
        t.table1.push_back(row);
        if (agent != "human" && !row.control) agents.push_back(row);
    }
    t.mean.agent = "mean";
    t.mean.label = agentLabel("mean");
    for (double TableRow::*f : {&TableRow::sr, &TableRow::spl, &TableRow::srSingle,
                                &TableRow::splSingle, &TableRow::srMulti, &TableRow::splMulti})
        t.mean.*f = meanOf(agents, f);
    // Over the same agents as the other columns, or not at all.
    t.mean.splRegion = std::any_of(agents.begin(), agents.end(),
                                   [](const TableRow& r) { return std::isnan(r.splRegion); })
                           ? kNaN
                           : meanOf(agents, &TableRow::splRegion);
    for (const TableRow& r : agents) {
        t.mean.episodes += r.episodes;
        t.mean.single += r.single;
        t.mean.multi += r.multi;
    }

    const auto method = byAgent.find("proreff");
    if (method != byAgent.end()) {
        const std::map<std::string, ChallengeMean> ours = byChallenge(method->second);
        for (const TableRow& row : t.table1) {
            if (row.agent == "proreff") continue;
            const std::map<std::string, ChallengeMean> theirs = byChallenge(byAgent.at(row.agent));
            std::vector<double> d;
            for (const auto& [c, m] : ours)
                if (theirs.count(c)) d.push_back(m.spl - theirs.at(c).spl);
            PairedDifference p{row.agent, row.label, int(d.size()), kNaN, {}};
            if (!d.empty()) {
                p.splDifference = meanOfValues(d);
                p.ci = bootstrapMean(d, hashText("paired:" + row.agent));
            }
            t.paired.push_back(p);
        }
    }

    // The humans played a subset of the challenges: each agent beside them on those only.
    const auto humans = byAgent.find("human");
    if (humans != byAgent.end()) {
        const std::map<std::string, ChallengeMean> ours = byChallenge(humans->second);
        for (const TableRow& row : t.table1) {
            if (row.agent == "human") continue;
            const std::map<std::string, ChallengeMean> theirs = byChallenge(byAgent.at(row.agent));
            std::vector<double> humanSr, humanSpl, agentSr, agentSpl, srDiff, splDiff;
            for (const auto& [c, m] : ours) {
                const auto it = theirs.find(c);
                if (it == theirs.end()) continue;
                humanSr.push_back(m.sr);
                humanSpl.push_back(m.spl);
                agentSr.push_back(it->second.sr);
                agentSpl.push_back(it->second.spl);
                srDiff.push_back(m.sr - it->second.sr);
                splDiff.push_back(m.spl - it->second.spl);
            }
            HumanPaired h;
            h.agent = row.agent;
            h.label = row.label;
            h.control = row.control;
            h.challenges = int(humanSr.size());
            const uint64_t seed = hashText("human-paired:" + row.agent);
            uint64_t k = 0;  // one stream per figure
            auto fill = [&](const std::vector<double>& values, double& mean, Interval& ci) {
                mean = meanOfValues(values);
                ci = bootstrapMean(values, seed + k++);
            };
            fill(humanSr, h.humanSr, h.humanSrCi);
            fill(humanSpl, h.humanSpl, h.humanSplCi);
            fill(agentSr, h.agentSr, h.agentSrCi);
            fill(agentSpl, h.agentSpl, h.agentSplCi);
            fill(srDiff, h.srDifference, h.srDifferenceCi);
            fill(splDiff, h.splDifference, h.splDifferenceCi);
            t.humanPaired.push_back(h);
        }
    }

    if (taus.size() > 1)
        for (double tau : taus) {
            std::vector<const Episode*> list;
            for (const Episode* e : all)
                if (e->agent == "proreff" && e->tau == tau) list.push_back(e);
            TableRow row = summarise("proreff", list);
            row.tau = tau;
            t.table2.push_back(row);
        }
    return t;
}

std::string formatTablesMarkdown(const BenchmarkTables& t) {
    std::string out = fmt::format(
        "Table I: object search (SR and SPL in %; ProReFF at tau = {}; 95% bootstrap intervals "
        "over challenges; SPL (region): l = the shortest path to where the episode could have "
        "succeeded)\n\n"
        "| Agent | SR | SPL | SR single-floor | SPL single-floor | SR multi-floor | "
        "SPL multi-floor | episodes | SR 95% | SPL 95% | SPL (region) |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|\n",
        t.table1Tau);
    for (const TableRow& r : t.table1)
        if (!r.control && r.agent != "human") out += markdownRow(r, r.label);
    if (!t.table1.empty()) out += markdownRow(t.mean, "*" + t.mean.label + "*");
    // The paper's order: the agents, their mean, the humans; then the controls under their own
    // heading.
    for (const TableRow& r : t.table1)
        if (r.agent == "human") out += markdownRow(r, r.label);
    bool rule = false;
    for (const TableRow& r : t.table1) {
        if (!r.control) continue;
        if (!rule)
            out +=
                "| *controls and ceilings: the same planner without what the field learned, or "
                "with what a perfect field would predict* | | | | | | | | | | |\n";
        rule = true;
        out += markdownRow(r, r.label);
    }
    if (!t.paired.empty()) {
        out +=
            "\nProReFF minus each agent, SPL in points on the challenges both ran (positive: "
            "ProReFF better; 95% bootstrap interval)\n\n"
            "| against | challenges | SPL difference | 95% |\n|---|---|---|---|\n";
        for (const PairedDifference& p : t.paired)
            out += fmt::format("| {} | {} | {} | {} |\n", p.label, p.challenges,
                               signedPoints(p.splDifference), interval(p.ci));
    }
    if (!t.table2.empty()) {
        out +=
            "\nTable II: ProReFF's exploit threshold tau (SR and SPL in %)\n\n"
            "| tau | SR | SPL | SR single-floor | SPL single-floor | SR multi-floor | "
            "SPL multi-floor | episodes | SR 95% | SPL 95% | SPL (region) |\n"
            "|---|---|---|---|---|---|---|---|---|---|---|\n";
        for (const TableRow& r : t.table2) out += markdownRow(r, fmt::format("{}", r.tau));
    }
    if (!t.humanPaired.empty()) {
        out +=
            "\nHumans beside each agent on the challenges the humans played (paired; 95% "
            "bootstrap intervals over challenges)\n\n"
            "| agent | challenges | human SR | agent SR | human SPL | agent SPL | "
            "human minus agent SPL | 95% |\n|---|---|---|---|---|---|---|---|\n";
        auto cell = [](double v, const Interval& ci) {
            return std::isfinite(ci.lo) ? percent(v) + " " + interval(ci) : percent(v);
        };
        for (const HumanPaired& h : t.humanPaired)
            out += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} |\n", h.label, h.challenges,
                               cell(h.humanSr, h.humanSrCi), cell(h.agentSr, h.agentSrCi),
                               cell(h.humanSpl, h.humanSplCi), cell(h.agentSpl, h.agentSplCi),
                               signedPoints(h.splDifference), interval(h.splDifferenceCi));
    }
    return out;
}

std::string formatTablesJson(const BenchmarkTables& t) {
    nlohmann::json rows = nlohmann::json::array(), tau = nlohmann::json::array();
    for (const TableRow& r : t.table1) rows.push_back(rowJson(r));
    for (const TableRow& r : t.table2) tau.push_back(rowJson(r));
    nlohmann::json paired = nlohmann::json::array();
    for (const PairedDifference& p : t.paired)
        paired.push_back({{"agent", p.agent},
                          {"label", p.label},
                          {"challenges", p.challenges},
                          {"spl_difference", num(p.splDifference)},
                          {"ci95", intervalJson(p.ci)}});
    nlohmann::json humans = nlohmann::json::array();
    for (const HumanPaired& h : t.humanPaired)
        humans.push_back({{"agent", h.agent},
                          {"label", h.label},
                          {"control", h.control},
                          {"challenges", h.challenges},
                          {"human_sr", num(h.humanSr)},
                          {"human_sr_ci95", intervalJson(h.humanSrCi)},
                          {"agent_sr", num(h.agentSr)},
                          {"agent_sr_ci95", intervalJson(h.agentSrCi)},
                          {"human_spl", num(h.humanSpl)},
                          {"human_spl_ci95", intervalJson(h.humanSplCi)},
                          {"agent_spl", num(h.agentSpl)},
                          {"agent_spl_ci95", intervalJson(h.agentSplCi)},
                          {"sr_difference", num(h.srDifference)},
                          {"sr_difference_ci95", intervalJson(h.srDifferenceCi)},
                          {"spl_difference", num(h.splDifference)},
                          {"spl_difference_ci95", intervalJson(h.splDifferenceCi)}});
    const nlohmann::json j = {
        {"table1", {{"tau", t.table1Tau}, {"rows", rows}, {"mean", rowJson(t.mean)}}},
        {"paired_with_proreff", paired},
        {"table2", tau},
        {"human_paired", humans}};
    return j.dump(1) + "\n";
}

}  // namespace proreff

namespace proreff {

void writeTables(const std::filesystem::path& dir, const BenchmarkTables& tables,
                 const std::string& stem) {
    writeFileAtomic(dir / (stem + ".md"), formatTablesMarkdown(tables));
    writeFileAtomic(dir / (stem + ".json"), formatTablesJson(tables));
}

}  // namespace proreff
