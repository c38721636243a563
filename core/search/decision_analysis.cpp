#include "core/search/decision_analysis.h"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <numeric>
#include <set>

#include "core/errors.h"
#include "core/search/agent_factory.h"
#include "core/search/benchmark_plan.h"
#include "core/search/benchmark_table.h"
#include "core/search/floor_grounds.h"
#include "core/search/search_world.h"

namespace proreff {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// The floor of viewpoint `id` of `episode`; throws DataError(source, ...) when it is unknown.
int requireFloor(const BuildingFloors& floors, const std::string& id, const Episode& episode,
                 const std::string& what, const std::string& source) {
    const int f = floors.viewpointFloor(id);
    if (f < 0)
        throw DataError(source,
                        fmt::format("episode {} / {}: {} '{}' is not a viewpoint of scan "
                                    "'{}' in the data folder (--data is not the folder "
                                    "this run played on?)",
                                    episode.agent, episode.challenge, what, id, episode.scan));
    return f;
}

std::string percent(int part, int whole) {
    const double s = decisionShare(part, whole);
    return std::isnan(s) ? "-" : fmt::format("{:.1f}%", 100 * s);
}

std::string number(double v) {
    return std::isnan(v) ? "-" : fmt::format("{:.1f}", v);
}

/// "p% (n)" of a count among a relation's decisions; "-" without decisions.
std::string countCell(int count, int decisions) {
    return decisions > 0 ? fmt::format("{} ({})", percent(count, decisions), count) : "-";
}

/// "p% (n of m)" for a figure over the decisions that have the thing; "-" when none has it.
std::string ofCell(int part, int whole) {
    return whole > 0 ? fmt::format("{} ({} of {})", percent(part, whole), part, whole) : "-";
}

/// Modes in the planner's order (exploit, explore, fallback), then the others sorted.
std::vector<std::string> modeOrder(const RelationFigures& a, const RelationFigures& b) {
    std::set<std::string> all;
    for (const auto* r : {&a, &b})
        for (const auto& [mode, n] : r->modes) all.insert(mode);
    std::vector<std::string> order;
    for (const char* m : {"exploit", "explore", "fallback"})
        if (all.erase(m)) order.emplace_back(m);
    order.insert(order.end(), all.begin(), all.end());
    return order;
}

std::vector<int> levelOrder(const RelationFigures& a, const RelationFigures& b) {
    std::set<int> all;
    for (const auto* r : {&a, &b})
        for (const auto& [level, n] : r->levels) all.insert(level);
    return {all.begin(), all.end()};
}

int countOf(const std::map<std::string, int>& m, const std::string& key) {
    const auto it = m.find(key);
    return it == m.end() ? 0 : it->second;
}
int countOf(const std::map<int, int>& m, int key) {
    const auto it = m.find(key);
    return it == m.end() ? 0 : it->second;
}

std::string rowTitle(const AgentDecisions& r) {
    return r.tau ? fmt::format("{} (tau = {})", agentLabel(r.agent), *r.tau) : agentLabel(r.agent);
}

nlohmann::json relationJson(const RelationFigures& r) {
    nlohmann::json modes = nlohmann::json::object(), levels = nlohmann::json::object();
    for (const auto& [mode, n] : r.modes)
        modes[mode] = {{"count", n}, {"share", decisionShare(n, r.decisions)}};
    for (const auto& [level, n] : r.levels)
        levels[std::to_string(level)] = {{"count", n}, {"share", decisionShare(n, r.decisions)}};
    return {{"decisions", r.decisions},
            {"modes", modes},
            {"levels", levels},
            {"goal_point",
             {{"finite", r.goalPoints},
              {"on_target_floor", r.goalPointsOnTarget},
              {"share", decisionShare(r.goalPointsOnTarget, r.goalPoints)}}},
            {"destination",
             {{"count", r.destinations},
              {"on_target_floor", r.destinationsOnTarget},
              {"share", decisionShare(r.destinationsOnTarget, r.destinations)}}}};
}

}  // namespace

int BuildingFloors::viewpointFloor(const std::string& id) const {
    const auto it = viewpoints.find(id);
    return it == viewpoints.end() ? -1 : it->second;
}

int BuildingFloors::pointFloor(const Eigen::Vector3f& p) const {
    return floorAtHeight(grounds, p.z(), slack);
}

BuildingFloors buildingFloors(const SearchWorld& world, double cameraHeight, double slack) {
    BuildingFloors out;
    out.slack = slack;
    const NavGraph& graph = world.graph();
    std::vector<double> cameraZ;
    for (int n = 0; n < graph.nodeCount(); ++n) {
        cameraZ.push_back(graph.position(n).z());
        out.viewpoints[graph.id(n)] = world.floors().at(static_cast<size_t>(n));
    }
    out.grounds = floorGrounds(cameraZ, world.floors(), cameraHeight);
    return out;
}

BuildingFloors loadBuildingFloors(const std::filesystem::path& data, const std::string& scan,
                                  double cameraHeight, double slack) {
    SearchWorldOptions options;
    options.encoders.clear();
    options.goals = false;
    return buildingFloors(SearchWorld(data, scan, options), cameraHeight, slack);
}

double FloorReach::neverShare() const {
    return decisionShare(never(), episodes);
}

double FloorReach::meanSteps() const {
    if (steps.empty()) return kNaN;
    return std::accumulate(steps.begin(), steps.end(), 0.0) / static_cast<double>(steps.size());
}

double FloorReach::medianSteps() const {
    if (steps.empty()) return kNaN;
    const size_t n = steps.size();
    return n % 2 ? steps[n / 2] : 0.5 * (steps[n / 2 - 1] + steps[n / 2]);
}

double decisionShare(int part, int whole) {
    return whole > 0 ? static_cast<double>(part) / whole : kNaN;
}

void DecisionAnalysis::add(const Episode& episode, const BuildingFloors& floors,
                           const std::string& source) {
    // Check every viewpoint first, so that a bad episode adds nothing.
    std::set<int> targets;
    for (const std::string& g : episode.goals)
        targets.insert(requireFloor(floors, g, episode, "goal", source));
    const int startFloor = requireFloor(floors, episode.start, episode, "start", source);
    for (const StepRecord& s : episode.decisions) {
        requireFloor(floors, s.at, episode, "decision viewpoint", source);
        if (!s.to.empty()) requireFloor(floors, s.to, episode, "destination", source);
        for (const std::string& p : s.passed)
            requireFloor(floors, p, episode, "passed viewpoint", source);
    }

    const bool uses = agentUsesTau(episode.agent);
    AgentDecisions& row = rows_[{episode.agent, uses ? episode.tau : 0.0}];
    row.agent = episode.agent;
    if (uses) row.tau = episode.tau;
    ++row.episodes;
    const auto onTarget = [&](int floor) { return targets.count(floor) > 0; };
    if (episode.multiFloor == onTarget(startFloor)) ++multiFloorMismatches_;

    std::optional<int> reachedAt;
    if (onTarget(startFloor)) reachedAt = 0;
    for (const StepRecord& s : episode.decisions) {
        RelationFigures& r =
            onTarget(floors.viewpointFloor(s.at)) ? row.targetFloor : row.otherFloor;
        ++r.decisions;
        ++r.modes[s.info.mode];
        ++r.levels[s.info.level];
        if (s.info.goalPoint.allFinite()) {
            ++r.goalPoints;
            if (onTarget(floors.pointFloor(s.info.goalPoint))) ++r.goalPointsOnTarget;
        }
        if (!s.to.empty()) {
            ++r.destinations;
            if (onTarget(floors.viewpointFloor(s.to))) ++r.destinationsOnTarget;
        }
        if (!reachedAt && std::any_of(s.passed.begin(), s.passed.end(), [&](const std::string& p) {
                return onTarget(floors.viewpointFloor(p));
            }))
            reachedAt = s.step;
    }
    if (episode.multiFloor) {
        ++row.reach.episodes;
        if (reachedAt) {
            auto& steps = row.reach.steps;
            steps.insert(std::upper_bound(steps.begin(), steps.end(), *reachedAt), *reachedAt);
        }
    }
}

std::vector<AgentDecisions> DecisionAnalysis::rows() const {
    std::vector<std::string> order = knownAgentNames();
    std::set<std::string> others;
    for (const auto& [key, row] : rows_)
        if (key.first != "human" && std::find(order.begin(), order.end(), key.first) == order.end())
            others.insert(key.first);
    order.insert(order.end(), others.begin(), others.end());
    order.push_back("human");
    std::vector<AgentDecisions> out;
    for (const std::string& agent : order)
        for (auto it = rows_.lower_bound({agent, -std::numeric_limits<double>::infinity()});
             it != rows_.end() && it->first.first == agent; ++it)
            out.push_back(it->second);
    return out;
}

std::string formatDecisionsMarkdown(const std::vector<AgentDecisions>& rows) {
    std::string out =
        "# Decisions by floor relation\n\n"
        "A decision is made on a target floor when one of its episode's goal viewpoints lies on "
        "the floor of the viewpoint it is made from, else on another floor. Modes and levels in % "
        "of the column's decisions (count); goal points (where finite) and destinations in % of "
        "the decisions that have one. Multi-floor episodes: none of their goals on the start's "
        "floor.\n";
    if (rows.empty()) out += "\nNo episodes.\n";
    for (const AgentDecisions& r : rows) {
        const RelationFigures &on = r.targetFloor, &off = r.otherFloor;
        out += fmt::format("\n## {}\n\n{} episode{}, {} multi-floor.\n\n", rowTitle(r), r.episodes,
                           r.episodes == 1 ? "" : "s", r.reach.episodes);
        out += "| | on a target floor | on another floor |\n|---|---|---|\n";
        out += fmt::format("| decisions | {} | {} |\n", on.decisions, off.decisions);
        for (const std::string& m : modeOrder(on, off))
            out += fmt::format("| mode {} | {} | {} |\n", m.empty() ? "(none)" : m,
                               countCell(countOf(on.modes, m), on.decisions),
                               countCell(countOf(off.modes, m), off.decisions));
        for (int l : levelOrder(on, off))
            out += fmt::format("| level {} | {} | {} |\n",
                               l < 0 ? std::string("none") : std::to_string(l),
                               countCell(countOf(on.levels, l), on.decisions),
                               countCell(countOf(off.levels, l), off.decisions));
        out += fmt::format("| goal point on a target floor | {} | {} |\n",
                           ofCell(on.goalPointsOnTarget, on.goalPoints),
                           ofCell(off.goalPointsOnTarget, off.goalPoints));
        out += fmt::format("| destination on a target floor | {} | {} |\n",
                           ofCell(on.destinationsOnTarget, on.destinations),
                           ofCell(off.destinationsOnTarget, off.destinations));
        const FloorReach& f = r.reach;
        if (f.episodes > 0)
            out += fmt::format(
                "\nMulti-floor episodes: {} never stood on a target floor ({} of {}); the {} "
                "that did got there after {} decisions on average (median {}).\n",
                percent(f.never(), f.episodes), f.never(), f.episodes, f.reached(),
                number(f.meanSteps()), number(f.medianSteps()));
    }
    return out;
}

std::string formatDecisionsJson(const std::vector<AgentDecisions>& rows) {
    nlohmann::json agents = nlohmann::json::array();
    for (const AgentDecisions& r : rows) {
        const FloorReach& f = r.reach;
        agents.push_back({{"agent", r.agent},
                          {"label", agentLabel(r.agent)},
                          {"tau", r.tau ? nlohmann::json(*r.tau) : nlohmann::json()},
                          {"episodes", r.episodes},
                          {"target_floor", relationJson(r.targetFloor)},
                          {"other_floor", relationJson(r.otherFloor)},
                          {"multi_floor",
                           {{"episodes", f.episodes},
                            {"reached", f.reached()},
                            {"never", f.never()},
                            {"never_share", f.neverShare()},
                            {"steps_mean", f.meanSteps()},
                            {"steps_median", f.medianSteps()},
                            {"steps", f.steps}}}});
    }
    return nlohmann::json{{"format", "proreff-decisions"}, {"version", 1}, {"agents", agents}}.dump(
               1) +
           "\n";
}

}  // namespace proreff
