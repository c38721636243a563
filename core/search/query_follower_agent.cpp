#include "core/search/query_follower_agent.h"

#include <cmath>
#include <limits>
#include <utility>

#include "core/search/agent_util.h"
#include "core/search/point_owners.h"
#include "core/search/search_world.h"

namespace proreff {
namespace {

constexpr float kNone = -std::numeric_limits<float>::infinity();

class QueryFollowerAgent : public Agent {
  public:
    QueryFollowerAgent(std::string name, std::string encoder)
        : name_(std::move(name)), encoder_(std::move(encoder)) {}
    std::string name() const override { return name_; }

    void reset(const EpisodeContext& context) override {
        world_ = context.world;
        owners_.bind(*world_, encoder_);
        similarity_ = world_->similarities(encoder_, context.challenge->target);
        const size_t n = size_t(world_->graph().nodeCount());
        visited_.assign(n, 0);
        score_.assign(n, kNone);
        bestPointOf_.assign(n, 0);
        best_ = kNone;
    }

    void observe(int node) override {
        visited_.at(size_t(node)) = 1;
        const PointRange r = world_->observation(encoder_, node);
        for (size_t i = r.begin; i < r.end; ++i) {
            const float s = similarity_[i];
            best_ = std::max(best_, s);
            const size_t owner = size_t(owners_.owner(i, node));
            if (s > score_[owner]) score_[owner] = s, bestPointOf_[owner] = i;
        }
    }

    Decision decide(int current) override {
        const NavGraph& graph = world_->graph();
        const std::vector<double>& d = graph.distanceRow(current);
        Decision out;
        out.info.bestSimilarity = std::isfinite(best_) ? best_ : 0.0;
        int choice = -1;
        for (int n = 0; n < graph.nodeCount(); ++n) {
            if (visited_[size_t(n)] || !std::isfinite(d[size_t(n)]) || score_[size_t(n)] == kNone)
                continue;
            if (choice < 0 || score_[size_t(n)] > score_[size_t(choice)] ||
                (score_[size_t(n)] == score_[size_t(choice)] && d[size_t(n)] < d[size_t(choice)]))
                choice = n;
        }
        if (choice >= 0) {
            out.target = choice;
            out.info.mode = "greedy";
            const auto pos = world_->cloud(encoder_).positions();
            const size_t p = bestPointOf_[size_t(choice)];
            out.info.goalPoint = {pos[3 * p], pos[3 * p + 1], pos[3 * p + 2]};
            return out;
        }
        return towardNearestUnvisited(std::move(out), graph, current, visited_);
    }

  private:
    std::string name_, encoder_;
    const SearchWorld* world_ = nullptr;
    PointOwners owners_;
    std::span<const float> similarity_;
    std::vector<char> visited_;
    std::vector<float> score_;
    std::vector<size_t> bestPointOf_;
    float best_ = kNone;
};

}  // namespace

std::unique_ptr<Agent> createQueryFollowerAgent(const std::string& name, const std::string& encoder,
                                                const AgentParams&) {
    return std::make_unique<QueryFollowerAgent>(name, encoder);
}

}  // namespace proreff
