#pragma once
// Agents by name: "proreff", "qf-dino", "qf-clip", "cow", "bfs", "dfs", "random".
#include <memory>
#include <string>
#include <vector>

#include "core/search/agent.h"
#include "core/search/agent_params.h"

namespace proreff {

/// The names createAgent() knows, in the paper's table order.
std::vector<std::string> knownAgentNames();

/// A new agent. Throws UsageError listing the known names for an unknown one, and (proreff)
/// DataError naming the model file when it is missing or its embedding width differs from the
/// DINO encoder's.
std::unique_ptr<Agent> createAgent(const std::string& name, const AgentParams& params);

/// Encoder roles the agent reads ("dino" for proreff / qf-dino, "clip" for qf-clip / cow).
std::vector<std::string> agentEncoders(const std::string& name);

}  // namespace proreff
