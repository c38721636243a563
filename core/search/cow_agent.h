#pragma once
// "cow", CLIP on Wheels: every observed clip-role point's cosine similarity to the target's text
// query. Frontier points: observed points farther than AgentParams::visitRadius (3D) from every
// visited viewpoint whose owner (the nearest viewpoint on the observer's floor, point_owners.h)
// is unvisited and reachable. When the best frontier similarity exceeds cowThreshold (default
// 0.3), go to that point's owner (mode "frontier", goalPoint = the point); otherwise a random
// exploration step to a uniformly drawn unvisited neighbour ("random", seeded by the episode's
// seed and AgentParams::seed), else the nearest unvisited viewpoint ("explore"), else stop.
// bestSimilarity: the max over every observed point.
#include <memory>

#include "core/search/agent.h"
#include "core/search/agent_params.h"

namespace proreff {

std::unique_ptr<Agent> createCowAgent(const AgentParams& params);

}  // namespace proreff
