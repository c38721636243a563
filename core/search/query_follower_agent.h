#pragma once
// "qf-dino" / "qf-clip", the Query Follower: every observed point's cosine similarity to the
// target's text query in the agent's encoder role (dino / clip); each point belongs to the
// nearest graph viewpoint on the floor of the viewpoint that observed it (point_owners.h); a
// viewpoint's score is the max similarity of its points. Each decision goes to the unvisited,
// reachable viewpoint with the highest score (mode "greedy"; ties: nearer by graph distance, then
// lower index; goalPoint = that viewpoint's best point); with no scored unvisited viewpoint, to
// the nearest unvisited one ("explore"); stops when every reachable viewpoint is visited.
// bestSimilarity: the max over every observed point.
#include <memory>
#include <string>

#include "core/search/agent.h"
#include "core/search/agent_params.h"

namespace proreff {

/// `name` "qf-dino" (the dino role's cloud) or "qf-clip" (the clip role's).
std::unique_ptr<Agent> createQueryFollowerAgent(const std::string& name, const std::string& encoder,
                                                const AgentParams& params);

}  // namespace proreff
