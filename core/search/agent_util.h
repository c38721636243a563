#pragma once
// Small helpers the baseline agents share.
#include <cstdint>
#include <vector>

#include "core/search/agent.h"
#include "core/world/nav_graph.h"

namespace proreff {

/// The unvisited node with the smallest graph distance from `current` (ties: lowest index);
/// -1 when every reachable node is visited.
int nearestUnvisited(const NavGraph& graph, int current, const std::vector<char>& visited);

/// `out` heading for nearestUnvisited (mode "explore"), or stopping (mode "stop") when every
/// reachable node is visited.
Decision towardNearestUnvisited(Decision out, const NavGraph& graph, int current,
                                const std::vector<char>& visited);

/// The random-number seed of an agent's episode: the episode's seed mixed with AgentParams::seed.
uint64_t agentRandomSeed(uint64_t episodeSeed, uint64_t paramsSeed);

}  // namespace proreff
