#include "core/search/simulator.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "core/errors.h"
#include "core/features/synth_random.h"
#include "core/search/episode_metrics.h"
#include "core/search/search_world.h"
#include "core/search/success_region.h"

namespace proreff {

uint64_t episodeSeed(uint64_t runSeed, const std::string& challengeId, const std::string& agent) {
    uint64_t h = synth::hashCombine(synth::hashString("proreff-episode"), runSeed);
    h = synth::hashString(challengeId, h);
    h = synth::hashString("/", h);
    return synth::hashString(agent, h);
}

EpisodeRunner::EpisodeRunner(const SearchWorld& world, const Challenge& challenge, Agent& agent,
                             const EpisodeOptions& options)
    : world_(world), challenge_(challenge), agent_(agent), options_(options) {
    const NavGraph& graph = world.graph();
    const std::string name = "challenge " + challenge.id;
    if (challenge.scan != world.scan())
        throw UsageError(name + ": scan '" + challenge.scan + "' is not the world's (" +
                         world.scan() + ")");
    const int start = graph.nodeOf(challenge.start);
    if (start < 0)
        throw UsageError(name + ": start '" + challenge.start + "' is not a viewpoint of " +
                         world.scan());
    goal_.assign(size_t(graph.nodeCount()), 0);
    visited_.assign(size_t(graph.nodeCount()), 0);
    double shortest = std::numeric_limits<double>::infinity();
    std::vector<int> goalNodes;
    for (const std::string& id : challenge.goals) {
        const int g = graph.nodeOf(id);
        if (g < 0)
            throw UsageError(name + ": goal '" + id + "' is not a viewpoint of " + world.scan());
        goal_[size_t(g)] = 1;
        goalNodes.push_back(g);
        shortest = std::min(shortest, graph.distance(start, g));
    }
    if (!world.hasEncoder(options.stopEncoder))
        throw UsageError(name + ": the world has no '" + options.stopEncoder +
                         "' cloud for the similarity stop test");
    stopScore_ = std::make_unique<SpinScorer>(world, options.stopEncoder, challenge.target,
                                              options.stopTest);
    const std::vector<char> region = successRegion(
        world, challenge.target, goalNodes, options.stopEncoder, options.tauStop, options.stopTest);
    double shortestRegion = std::numeric_limits<double>::infinity();
    for (int v = 0; v < graph.nodeCount(); ++v)
        if (region[size_t(v)]) shortestRegion = std::min(shortestRegion, graph.distance(start, v));

    episode_.agent = agent.name();
    episode_.challenge = challenge.id;
    episode_.scan = challenge.scan;
    episode_.start = challenge.start;
    episode_.target = challenge.target;
    episode_.goals = challenge.goals;
    episode_.shortest = shortest;
    episode_.shortestRegion = shortestRegion;
    episode_.multiFloor = challenge.multiFloor;
    episode_.seed = episodeSeed(options.seed, challenge.id, episode_.agent);
    episode_.runSeed = options.seed;

    EpisodeContext context;
    context.world = &world;
    context.challenge = &challenge_;
    context.startNode = start;
    context.seed = episode_.seed;
    agent.reset(context);
    current_ = start;
    episode_.path.push_back(challenge.start);
    arrive(start);
    if (!done_ && options.maxSteps <= 0) {
        done_ = true;
        episode_.stopReason = "max_steps";
    }
    updateSpl();
}

bool EpisodeRunner::arrive(int node) {
    current_ = node;
    if (!visited_[size_t(node)]) {
        visited_[size_t(node)] = 1;
        agent_.observe(node);
        if (goal_[size_t(node)]) {
            episode_.success = true;
            episode_.stopReason = "goal";
        } else {
            if ((*stopScore_)(node) > options_.tauStop) {
                episode_.success = true;
                episode_.stopReason = "similarity";
            }
        }
    }
    if (episode_.success) done_ = true;
    return done_;
}

EpisodeRunner::~EpisodeRunner() = default;

bool EpisodeRunner::done() const {
    return done_;
}
int EpisodeRunner::current() const {
    return current_;
}

const Episode& EpisodeRunner::episode() const {
    return episode_;
}

void EpisodeRunner::step() {
    if (done_) return;
    const NavGraph& graph = world_.graph();
    const auto t0 = std::chrono::steady_clock::now();
    Decision decision = agent_.decide(current_);
    const auto t1 = std::chrono::steady_clock::now();
    decision.info.milliseconds = std::chrono::duration<double, std::milli>(t1 - t0).count();
    if (!options_.recordCells) decision.info.cells.clear();

    StepRecord record;
    record.step = int(episode_.decisions.size()) + 1;
    if (options_.step == StepCount::Decision) ++episode_.steps;  // Edge: move() counts the edges
    record.at = graph.id(current_);
    const int target = decision.target;
    const bool valid = target >= 0 && target < graph.nodeCount();
    if (!decision.stop && valid) record.to = graph.id(target);
    if (decision.stop) {
        if (decision.info.mode.empty()) decision.info.mode = "stop";
        done_ = true;
        episode_.stopReason = "agent_stop";
    } else if (valid && target != current_ && std::isfinite(graph.distance(current_, target))) {
        move(target, record);
    }  // else: a wasted step (the current node, an unknown or an unreachable one)
    if (options_.step == StepCount::Edge && record.passed.empty()) ++episode_.steps;  // moved none
    record.info = std::move(decision.info);
    episode_.decisions.push_back(std::move(record));
    if (!done_ && episode_.steps >= options_.maxSteps) {
        done_ = true;
        episode_.stopReason = "max_steps";
    }
    updateSpl();
}

void EpisodeRunner::move(int target, StepRecord& record) {
    const NavGraph& graph = world_.graph();
    const std::vector<int> path = graph.shortestPath(current_, target);
    for (size_t k = 1; k < path.size(); ++k) {
        if (options_.step == StepCount::Edge) {
            if (episode_.steps >= options_.maxSteps) break;  // cut: step() ends the episode
            ++episode_.steps;
        }
        episode_.pathLength += graph.edgeLength(path[k - 1], path[k]);
        episode_.path.push_back(graph.id(path[k]));
        record.passed.push_back(graph.id(path[k]));
        current_ = path[k];
        const bool observed = options_.observe == ObserveRule::Path || path[k] == target;
        if (observed && arrive(path[k])) break;
    }
}

void EpisodeRunner::updateSpl() {
    episode_.spl =
        successWeightedPathLength(episode_.success, episode_.shortest, episode_.pathLength);
    episode_.splRegion =
        successWeightedPathLength(episode_.success, episode_.shortestRegion, episode_.pathLength);
}

void EpisodeRunner::run() {
    while (!done_) step();
}

Episode runEpisode(const SearchWorld& world, const Challenge& challenge, Agent& agent,
                   const EpisodeOptions& options) {
    EpisodeRunner runner(world, challenge, agent, options);
    runner.run();
    return runner.episode();
}

}  // namespace proreff
