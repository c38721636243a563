#pragma once
// "random" (the paper's Random): each decision moves to a viewpoint drawn uniformly from the
// unvisited viewpoints reachable from the current one (any distance away; the simulator walks the
// shortest path and observes every viewpoint passed), from a generator seeded by the episode's
// seed and AgentParams::seed. Stops when every reachable viewpoint is visited.
#include <memory>

#include "core/search/agent.h"
#include "core/search/agent_params.h"

namespace proreff {

std::unique_ptr<Agent> createRandomAgent(const AgentParams& params);

}  // namespace proreff
