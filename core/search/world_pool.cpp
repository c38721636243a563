#include "core/search/world_pool.h"

#include <fmt/core.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <tuple>

#include "core/errors.h"
#include "core/search/agent_factory.h"
#include "core/search/benchmark_plan.h"
#include "core/search/benchmark_table.h"
#include "core/search/table_format.h"
#include "core/util/rng.h"

namespace proreff {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Per agent, per challenge id, the challenge's means in one world.
using WorldMeans = std::map<std::string, std::map<std::string, ChallengeMean>>;

enum class Floors { All, Single, Multi };

bool keeps(Floors f, const ChallengeMean& m) {
    return f == Floors::All || (f == Floors::Multi) == m.multiFloor;
}

double meanOf(const std::vector<double>& v) {
    if (v.empty()) return kNaN;
    double sum = 0;
    for (double x : v) sum += x;
    return sum / double(v.size());
}

/// The mean over worlds (with values) of each world's mean.
double meanOfMeans(const std::vector<std::vector<double>>& values) {
    std::vector<double> worldMeans;
    for (const auto& v : values)
        if (!v.empty()) worldMeans.push_back(meanOf(v));
    return meanOf(worldMeans);
}

PooledValue pooled(const std::vector<std::vector<double>>& values, uint64_t seed, int resamples) {
    return {meanOfMeans(values), hierarchicalBootstrap(values, seed, resamples)};
}

/// Per world, the chosen figure of `agent`'s challenges (of the floor kind).
std::vector<std::vector<double>> valuesOf(const std::vector<WorldMeans>& worlds,
                                          const std::string& agent, Floors floors,
                                          double ChallengeMean::*field) {
    std::vector<std::vector<double>> out(worlds.size());
    for (size_t w = 0; w < worlds.size(); ++w) {
        const auto it = worlds[w].find(agent);
        if (it == worlds[w].end()) continue;
        for (const auto& [c, m] : it->second)
            if (keeps(floors, m)) out[w].push_back(m.*field);
    }
    return out;
}

/// Per world, SPL of `a` minus SPL of `b` on the challenges (of the floor kind) both ran.
std::vector<std::vector<double>> differencesOf(const std::vector<WorldMeans>& worlds,
                                               const std::string& a, const std::string& b,
                                               Floors floors) {
    std::vector<std::vector<double>> out(worlds.size());
    for (size_t w = 0; w < worlds.size(); ++w) {
        const auto ia = worlds[w].find(a), ib = worlds[w].find(b);
        if (ia == worlds[w].end() || ib == worlds[w].end()) continue;
        for (const auto& [c, m] : ia->second) {
            const auto it = ib->second.find(c);
            if (it != ib->second.end() && keeps(floors, m))
                out[w].push_back(m.spl - it->second.spl);
        }
    }
    return out;
}

int countWorlds(const std::vector<std::vector<double>>& values) {
    return int(
        std::count_if(values.begin(), values.end(), [](const auto& v) { return !v.empty(); }));
}

int countValues(const std::vector<std::vector<double>>& values) {
    size_t n = 0;
    for (const auto& v : values) n += v.size();
    return int(n);
}

PooledDifference difference(const std::vector<WorldMeans>& worlds, const std::string& agent,
                            uint64_t seed, int resamples) {
    PooledDifference d;
    d.agent = agent;
    d.label = agentLabel(agent);
    const auto all = differencesOf(worlds, "proreff", agent, Floors::All);
    d.worlds = countWorlds(all);
    d.challenges = countValues(all);
    d.spl = pooled(all, seed, resamples);
    d.splSingle =
        pooled(differencesOf(worlds, "proreff", agent, Floors::Single), seed + 1, resamples);
    d.splMulti =
        pooled(differencesOf(worlds, "proreff", agent, Floors::Multi), seed + 2, resamples);
    return d;
}

/// (P - N) / (E - N) with one draw of worlds and challenges for numerator and denominator.
PooledValue shareOfGain(const std::vector<std::vector<double>>& learned,
                        const std::vector<std::vector<double>>& reachable, uint64_t seed,
                        int resamples) {
    PooledValue out;
    out.value = meanOfMeans(learned) / meanOfMeans(reachable);
    std::vector<size_t> used;
    for (size_t w = 0; w < learned.size(); ++w)
        if (!learned[w].empty()) used.push_back(w);
    if (used.empty()) return out;
    Rng rng(seed);
    std::vector<double> ratios(size_t(std::max(resamples, 0)));
    for (double& r : ratios) {
        double num = 0, den = 0;
        for (size_t k = 0; k < used.size(); ++k) {
            const size_t w = used[size_t(rng.uniformInt(0, int(used.size()) - 1))];
            const int n = int(learned[w].size());
            double a = 0, b = 0;
            for (int i = 0; i < n; ++i) {
                const auto j = size_t(rng.uniformInt(0, n - 1));
                a += learned[w][j];
                b += reachable[w][j];
            }
            num += a / n;
            den += b / n;
        }
        r = num / den;
    }
    out.ci = percentileInterval(std::move(ratios));
    return out;
}

}  // namespace

Interval hierarchicalBootstrap(const std::vector<std::vector<double>>& values, uint64_t seed,
                               int resamples, double level) {
    std::vector<size_t> used;
    for (size_t w = 0; w < values.size(); ++w)
        if (!values[w].empty()) used.push_back(w);
    if (used.empty() || resamples < 1) return {};
    Rng rng(seed);
    std::vector<double> means(static_cast<size_t>(resamples));
    for (double& m : means) {
        double total = 0;
        for (size_t k = 0; k < used.size(); ++k) {
            const std::vector<double>& v =
                values[used[size_t(rng.uniformInt(0, int(used.size()) - 1))]];
            const int n = int(v.size());
            double sum = 0;
            for (int i = 0; i < n; ++i) sum += v[size_t(rng.uniformInt(0, n - 1))];
            total += sum / n;
        }
        m = total / double(used.size());
    }
    return percentileInterval(std::move(means), level);
}

PooledTables poolWorlds(const std::vector<WorldEpisodes>& worlds, std::optional<double> tau,
                        int resamples) {
    if (worlds.empty()) throw UsageError("pooling worlds: no world given");
    PooledTables t;
    std::set<double> taus;
    std::set<std::string> labels, agents;
    for (const WorldEpisodes& w : worlds) {
        if (w.episodes.empty()) throw UsageError("pooling worlds: " + w.label + " has no episode");
        if (!labels.insert(w.label).second)
            throw UsageError("pooling worlds: two worlds are labelled " + w.label);
        t.worlds.push_back(w.label);
        for (const Episode& e : w.episodes) {
            if (e.agent == "human") continue;
            agents.insert(e.agent);
            if (e.agent == "proreff") taus.insert(e.tau);
        }
    }
    t.tau = tau ? *tau : taus.empty() ? 0.3 : *taus.begin();
    if (!tau)
        for (double x : taus)
            if (std::abs(x - 0.3) < 1e-9) t.tau = x;

    std::vector<WorldMeans> means(worlds.size());
    for (size_t w = 0; w < worlds.size(); ++w) {
        std::map<std::string, std::vector<const Episode*>> byAgent;
        for (const Episode& e : worlds[w].episodes)
            if (e.agent != "human" && (!agentUsesTau(e.agent) || std::abs(e.tau - t.tau) < 1e-9))
                byAgent[e.agent].push_back(&e);
        for (auto& [agent, list] : byAgent) {
            std::sort(list.begin(), list.end(), [](const Episode* a, const Episode* b) {
                return std::tie(a->challenge, a->spl, a->success, a->steps) <
                       std::tie(b->challenge, b->spl, b->success, b->steps);
            });
            means[w][agent] = byChallenge(list);
        }
    }

    std::vector<std::string> order;
    for (const std::string& a : knownAgentNames())
        if (agents.count(a)) order.push_back(a);
    for (const std::string& a : agents)
        if (std::find(order.begin(), order.end(), a) == order.end()) order.push_back(a);

    for (const std::string& agent : order) {
        PooledRow r;
        r.agent = agent;
        r.label = agentLabel(agent);
        r.control = agentUsesTau(agent) && agent != "proreff";
        const uint64_t seed = hashText("pooled:" + agent);
        const auto spl = valuesOf(means, agent, Floors::All, &ChallengeMean::spl);
        r.worlds = countWorlds(spl);
        r.challenges = countValues(spl);
        for (const WorldEpisodes& w : worlds)
            for (const Episode& e : w.episodes)
                r.episodes +=
                    e.agent == agent && (!agentUsesTau(agent) || std::abs(e.tau - t.tau) < 1e-9);
        r.spl = pooled(spl, seed, resamples);
        r.sr = pooled(valuesOf(means, agent, Floors::All, &ChallengeMean::sr), seed + 1, resamples);
        r.splSingle = pooled(valuesOf(means, agent, Floors::Single, &ChallengeMean::spl), seed + 2,
                             resamples);
        r.splMulti =
            pooled(valuesOf(means, agent, Floors::Multi, &ChallengeMean::spl), seed + 3, resamples);
        t.rows.push_back(r);
    }

    const bool hasProreff = agents.count("proreff") > 0;
    if (hasProreff)
        for (const std::string& agent : order)
            if (agent != "proreff")
                t.differences.push_back(
                    difference(means, agent, hashText("pooled-paired:" + agent), resamples));

    for (size_t w = 0; w < worlds.size(); ++w) {
        WorldRow row;
        row.label = worlds[w].label;
        const std::vector<WorldMeans> one{means[w]};
        if (const auto it = means[w].find("proreff"); it != means[w].end()) {
            row.challenges = int(it->second.size());
            for (const auto& [c, m] : it->second) row.multiFloor += m.multiFloor;
            row.proreffSpl = pooled(valuesOf(one, "proreff", Floors::All, &ChallengeMean::spl),
                                    hashText("world:" + row.label), resamples);
            for (const std::string& agent : order)
                if (agent != "proreff")
                    row.differences.push_back(
                        difference(one, agent, hashText("world-paired:" + row.label + ":" + agent),
                                   resamples));
        }
        t.perWorld.push_back(row);
    }

    if (hasProreff && agents.count("proreff-nofield") && agents.count("proreff-empirical")) {
        // The challenges all three ran, paired: P - N and E - N on the same challenges.
        std::vector<std::vector<double>> learned(worlds.size()), reachable(worlds.size());
        for (size_t w = 0; w < worlds.size(); ++w) {
            const auto p = means[w].find("proreff"), n = means[w].find("proreff-nofield"),
                       e = means[w].find("proreff-empirical");
            if (p == means[w].end() || n == means[w].end() || e == means[w].end()) continue;
            for (const auto& [c, m] : p->second) {
                const auto in = n->second.find(c), ie = e->second.find(c);
                if (in == n->second.end() || ie == e->second.end()) continue;
                learned[w].push_back(m.spl - in->second.spl);
                reachable[w].push_back(ie->second.spl - in->second.spl);
            }
        }
        t.learnedGain = pooled(learned, hashText("gain:learned"), resamples);
        t.reachableGain = pooled(reachable, hashText("gain:reachable"), resamples);
        t.reachableShare = shareOfGain(learned, reachable, hashText("gain:share"), resamples);
    }
    return t;
}

namespace {

std::string withCi(const PooledValue& v, bool signedValue = false) {
    if (!std::isfinite(v.value)) return "-";
    return (signedValue ? signedPoints(v.value) : percent(v.value)) + " " + interval(v.ci);
}

nlohmann::json valueJson(const PooledValue& v) {
    return {
        {"value", std::isfinite(v.value) ? nlohmann::json(v.value) : nlohmann::json()},
        {"ci95", std::isfinite(v.ci.lo) ? nlohmann::json({v.ci.lo, v.ci.hi}) : nlohmann::json()}};
}

nlohmann::json differenceJson(const PooledDifference& d) {
    return {{"agent", d.agent},
            {"label", d.label},
            {"worlds", d.worlds},
            {"challenges", d.challenges},
            {"spl", valueJson(d.spl)},
            {"spl_single_floor", valueJson(d.splSingle)},
            {"spl_multi_floor", valueJson(d.splMulti)}};
}

}  // namespace

std::string formatPooledMarkdown(const PooledTables& t) {
    std::string out = fmt::format(
        "Table I over {} worlds ({}): SR and SPL in %, ProReFF at tau = {}; each figure the mean "
        "over worlds of the world's mean over challenges; 95% intervals from a hierarchical "
        "bootstrap (worlds, then challenges within each)\n\n"
        "| Agent | worlds | challenges | episodes | SR | SPL | SPL single-floor | SPL "
        "multi-floor |\n|---|---|---|---|---|---|---|---|\n",
        t.worlds.size(), fmt::format("{}", fmt::join(t.worlds, ", ")), t.tau);
    bool rule = false;
    for (int pass = 0; pass < 2; ++pass)
        for (const PooledRow& r : t.rows) {
            if (r.control != (pass == 1)) continue;
            if (pass == 1 && !rule) {
                out += "| *controls and ceilings* | | | | | | | |\n";
                rule = true;
            }
            out += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} |\n", r.label, r.worlds,
                               r.challenges, r.episodes, withCi(r.sr), withCi(r.spl),
                               withCi(r.splSingle), withCi(r.splMulti));
        }
    if (!t.differences.empty()) {
        out +=
            "\nProReFF minus each agent, SPL points on the challenges both ran (positive: "
            "ProReFF better; hierarchical 95% interval)\n\n"
            "| against | worlds | challenges | SPL | single-floor | multi-floor |\n"
            "|---|---|---|---|---|---|\n";
        for (const PooledDifference& d : t.differences)
            out += fmt::format("| {} | {} | {} | {} | {} | {} |\n", d.label, d.worlds, d.challenges,
                               withCi(d.spl, true), withCi(d.splSingle, true),
                               withCi(d.splMulti, true));
    }
    if (t.reachableShare) {
        out += fmt::format(
            "\nThe learned field's share of the reachable gain: (ProReFF - no field) / "
            "(empirical - no field) = {} / {} = {}",
            withCi(t.learnedGain, true), withCi(t.reachableGain, true),
            std::isfinite(t.reachableShare->value)
                ? fmt::format("{:.2f} [{:.2f}, {:.2f}]", t.reachableShare->value,
                              t.reachableShare->ci.lo, t.reachableShare->ci.hi)
                : "-");
        if (!(t.reachableGain.value > 0))
            out +=
                ". The empirical ceiling gains nothing over the no-field planner here: no field "
                "of this kind can help this planner on this benchmark, so the share is not "
                "meaningful.";
        else if (!(t.reachableGain.ci.lo > 0))
            out +=
                ". The ceiling's gain over the no-field planner is not distinguishable from "
                "zero, so the share is poorly determined.";
        out += "\n";
    }
    if (!t.perWorld.empty() && !t.differences.empty()) {
        out +=
            "\nPer world: ProReFF's SPL and ProReFF minus each agent (SPL points, 95% interval "
            "over that world's challenges)\n\n| world | challenges (multi-floor) | ProReFF";
        for (const PooledDifference& d : t.differences) out += " | " + d.label;
        out += " |\n|---|---|---";
        for (size_t i = 0; i < t.differences.size(); ++i) out += "|---";
        out += "|\n";
        for (const WorldRow& w : t.perWorld) {
            out += fmt::format("| {} | {} ({}) | {}", w.label, w.challenges, w.multiFloor,
                               withCi(w.proreffSpl));
            for (const PooledDifference& d : w.differences) out += " | " + withCi(d.spl, true);
            for (size_t i = w.differences.size(); i < t.differences.size(); ++i) out += " | -";
            out += " |\n";
        }
    }
    return out;
}

std::string formatPooledJson(const PooledTables& t) {
    nlohmann::json rows = nlohmann::json::array(), diffs = nlohmann::json::array(),
                   perWorld = nlohmann::json::array();
    for (const PooledRow& r : t.rows)
        rows.push_back({{"agent", r.agent},
                        {"label", r.label},
                        {"control", r.control},
                        {"worlds", r.worlds},
                        {"challenges", r.challenges},
                        {"episodes", r.episodes},
                        {"sr", valueJson(r.sr)},
                        {"spl", valueJson(r.spl)},
                        {"spl_single_floor", valueJson(r.splSingle)},
                        {"spl_multi_floor", valueJson(r.splMulti)}});
    for (const PooledDifference& d : t.differences) diffs.push_back(differenceJson(d));
    for (const WorldRow& w : t.perWorld) {
        nlohmann::json d = nlohmann::json::array();
        for (const PooledDifference& x : w.differences) d.push_back(differenceJson(x));
        perWorld.push_back({{"world", w.label},
                            {"challenges", w.challenges},
                            {"multi_floor", w.multiFloor},
                            {"proreff_spl", valueJson(w.proreffSpl)},
                            {"paired_with_proreff", d}});
    }
    nlohmann::json out = {{"tau", t.tau},
                          {"worlds", t.worlds},
                          {"rows", rows},
                          {"paired_with_proreff", diffs},
                          {"per_world", perWorld}};
    if (t.reachableShare)
        out["reachable_gain"] = {{"learned", valueJson(t.learnedGain)},
                                 {"reachable", valueJson(t.reachableGain)},
                                 {"share", valueJson(*t.reachableShare)}};
    return out.dump(1) + "\n";
}

}  // namespace proreff
