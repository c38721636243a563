#include "core/search/agent_factory.h"

#include "core/errors.h"
#include "core/features/encoder_role.h"
#include "core/search/bfs_agent.h"
#include "core/search/cow_agent.h"
#include "core/search/dfs_agent.h"
#include "core/search/proreff_agent.h"
#include "core/search/query_follower_agent.h"
#include "core/search/random_agent.h"

namespace proreff {

std::vector<std::string> knownAgentNames() {
    return {"random",
            "bfs",
            "dfs",
            "cow",
            "qf-clip",
            "qf-dino",
            "proreff",
            "proreff-blind",
            "proreff-nofield",
            "proreff-empirical",
            "proreff-gt"};
}

std::unique_ptr<Agent> createAgent(const std::string& name, const AgentParams& params) {
    if (name == "random") return createRandomAgent(params);
    if (name == "bfs") return createBfsAgent();
    if (name == "dfs") return createDfsAgent();
    if (name == "cow") return createCowAgent(params);
    if (name == "qf-clip") return createQueryFollowerAgent(name, kClipRole, params);
    if (name == "qf-dino") return createQueryFollowerAgent(name, kDinoRole, params);
    if (name == "proreff") return createProreffAgent(params);
    if (name == "proreff-blind") return createProreffAgent(params, FieldUse::Blind);
    if (name == "proreff-nofield") return createProreffAgent(params, FieldUse::None);
    if (name == "proreff-empirical") return createProreffAgent(params, FieldUse::Empirical);
    if (name == "proreff-gt") return createProreffAgent(params, FieldUse::Truth);
    std::string known;
    for (const std::string& n : knownAgentNames()) known += (known.empty() ? "" : ", ") + n;
    throw UsageError("unknown agent '" + name + "' (known: " + known + ")");
}

std::vector<std::string> agentEncoders(const std::string& name) {
    if (name.rfind("proreff", 0) == 0 || name == "qf-dino") return {kDinoRole};
    if (name == "qf-clip" || name == "cow") return {kClipRole};
    return {};
}

}  // namespace proreff
