#include "core/search/cow_agent.h"

#include <cmath>
#include <limits>
#include <utility>

#include "core/features/encoder_role.h"
#include "core/search/agent_util.h"
#include "core/search/point_owners.h"
#include "core/search/search_world.h"
#include "core/util/rng.h"

namespace proreff {
namespace {

constexpr const char* kEncoder = kClipRole;

class CowAgent : public Agent {
  public:
    explicit CowAgent(const AgentParams& params) : params_(params) {}
    std::string name() const override { return "cow"; }

    void reset(const EpisodeContext& context) override {
        world_ = context.world;
        owners_.bind(*world_, kEncoder);
        similarity_ = world_->similarities(kEncoder, context.challenge->target);
        visited_.assign(size_t(world_->graph().nodeCount()), 0);
        visitedNodes_.clear();
        points_.clear();
        best_ = -std::numeric_limits<float>::infinity();
        rng_ = Rng(agentRandomSeed(context.seed, params_.seed));
    }

    void observe(int node) override {
        visited_.at(size_t(node)) = 1;
        visitedNodes_.push_back(node);
        const Eigen::Vector3f at = world_->graph().position(node).cast<float>();
        const float r2 = float(params_.visitRadius * params_.visitRadius);
        for (Observed& p : points_)
            if (!p.visited && (p.position - at).squaredNorm() <= r2) p.visited = true;
        const auto pos = world_->cloud(kEncoder).positions();
        const PointRange range = world_->observation(kEncoder, node);
        for (size_t i = range.begin; i < range.end; ++i) {
            Observed p{
                i, {pos[3 * i], pos[3 * i + 1], pos[3 * i + 2]}, owners_.owner(i, node), false};
            for (int v : visitedNodes_)
                if ((p.position - world_->graph().position(v).cast<float>()).squaredNorm() <= r2)
                    p.visited = true;
            best_ = std::max(best_, similarity_[i]);
            points_.push_back(p);
        }
    }

    Decision decide(int current) override {
        const NavGraph& graph = world_->graph();
        const std::vector<double>& d = graph.distanceRow(current);
        Decision out;
        out.info.bestSimilarity = std::isfinite(best_) ? best_ : 0.0;
        const Observed* frontier = nullptr;
        for (const Observed& p : points_) {
            if (p.visited || visited_[size_t(p.owner)] || !std::isfinite(d[size_t(p.owner)]))
                continue;
            if (!frontier || similarity_[p.index] > similarity_[frontier->index]) frontier = &p;
        }
        if (frontier && similarity_[frontier->index] > params_.cowThreshold) {
            out.target = frontier->owner;
            out.info.mode = "frontier";
            out.info.goalPoint = frontier->position;
            return out;
        }
        std::vector<int> unvisited;
        for (const auto& n : graph.neighbours(current))
            if (!visited_[size_t(n.node)]) unvisited.push_back(n.node);
        if (!unvisited.empty()) {
            out.target = unvisited[size_t(rng_.uniformInt(0, int(unvisited.size()) - 1))];
            out.info.mode = "random";
            return out;
        }
        return towardNearestUnvisited(std::move(out), graph, current, visited_);
    }

  private:
    struct Observed {
        size_t index;
        Eigen::Vector3f position;
        int owner;
        bool visited;
    };
    AgentParams params_;
    const SearchWorld* world_ = nullptr;
    PointOwners owners_;
    std::span<const float> similarity_;
    std::vector<char> visited_;
    std::vector<int> visitedNodes_;
    std::vector<Observed> points_;
    float best_ = 0;
    Rng rng_{0};
};

}  // namespace

std::unique_ptr<Agent> createCowAgent(const AgentParams& params) {
    return std::make_unique<CowAgent>(params);
}

}  // namespace proreff
