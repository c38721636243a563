#include "core/search/random_agent.h"

#include <cmath>

#include "core/search/agent_util.h"
#include "core/search/search_world.h"
#include "core/util/rng.h"

namespace proreff {
namespace {

class RandomAgent : public Agent {
  public:
    explicit RandomAgent(uint64_t seed) : paramsSeed_(seed) {}
    std::string name() const override { return "random"; }
    void reset(const EpisodeContext& context) override {
        graph_ = &context.world->graph();
        visited_.assign(size_t(graph_->nodeCount()), 0);
        rng_ = Rng(agentRandomSeed(context.seed, paramsSeed_));
    }
    void observe(int node) override { visited_[size_t(node)] = 1; }
    Decision decide(int current) override {
        Decision d;
        const std::vector<double>& distance = graph_->distanceRow(current);
        std::vector<int> candidates;
        for (int n = 0; n < graph_->nodeCount(); ++n)
            if (!visited_[size_t(n)] && n != current && std::isfinite(distance[size_t(n)]))
                candidates.push_back(n);
        if (candidates.empty()) {
            d.stop = true;
            d.info.mode = "stop";
            return d;
        }
        d.target = candidates[size_t(rng_.uniformInt(0, int(candidates.size()) - 1))];
        d.info.mode = "random";
        return d;
    }

  private:
    uint64_t paramsSeed_;
    const NavGraph* graph_ = nullptr;
    std::vector<char> visited_;
    Rng rng_{0};
};

}  // namespace

std::unique_ptr<Agent> createRandomAgent(const AgentParams& params) {
    return std::make_unique<RandomAgent>(params.seed);
}

}  // namespace proreff
