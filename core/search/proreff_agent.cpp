// The ProReFF agent: a SemanticMap of the synth-dino observations, the ProreffPlanner's decision
// (proreff_planner.h documents the rule), and the mapping of its goal point to a graph node:
//  - floors: floor k's ground is the median camera z of the world's floor-k viewpoints minus
//    params.cameraHeight; the map's cells are per floor (semantic_map.h);
//  - observe(node) adds the node's 360-degree observation and marks it visited;
//  - decide(): the goal point goes to the unvisited reachable viewpoint nearest to it
//    horizontally on the goal's floor, else (none left there) nearest in 3D on any floor;
//    without a goal point, to the unvisited viewpoint nearest along the graph; stop when no
//    unvisited viewpoint is reachable.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>

#include "core/errors.h"
#include "core/field/field_io.h"
#include "core/search/floor_grounds.h"
#include "core/search/map_options.h"
#include "core/search/proreff_agent.h"
#include "core/search/proreff_planner.h"
#include "core/search/search_world.h"
#include "core/synthhouse/catalogue.h"

namespace proreff {
namespace {

constexpr const char* kEncoder = "synth-dino";
constexpr int kDinoDim = 768;

class ProreffAgent final : public Agent {
  public:
    ProreffAgent(const AgentParams& params, FieldUse use, std::optional<LoadedField> loaded)
        : params_(params), use_(use), planner_(params) {
        if (loaded) field_ = std::move(loaded->field);
    }

    std::string name() const override {
        return use_ == FieldUse::Query   ? "proreff"
               : use_ == FieldUse::Blind ? "proreff-blind"
                                         : "proreff-nofield";
    }

    void reset(const EpisodeContext& context) override {
        if (!context.world || !context.challenge)
            throw UsageError("proreff agent: reset() needs a world and a challenge");
        world_ = context.world;
        const StoredFeatureCloud& cloud = world_->cloud(kEncoder);
        if (field_ && cloud.dim() != field_->embeddingDim())
            throw DataError(params_.model, "the field's embedding width " +
                                               std::to_string(field_->embeddingDim()) +
                                               " differs from the " + kEncoder + " cloud's " +
                                               std::to_string(cloud.dim()));
        const NavGraph& graph = world_->graph();
        visited_.assign(static_cast<size_t>(graph.nodeCount()), 0);
        floorGround_ = floorGrounds();
        map_.emplace(cloud.dim(), semanticMapOptions(params_, floorGround_));
        const Eigen::VectorXf& q = world_->textQuery(kEncoder, context.challenge->target);
        map_->setQuery(q);
        AgentParams episode = params_;
        episode.seed = context.seed;
        planner_ = ProreffPlanner(episode);
        planner_.reset(levels(q));
    }

    void observe(int node) override {
        const StoredFeatureCloud& cloud = world_->cloud(kEncoder);
        const PointRange r = world_->observation(kEncoder, node);
        const auto dim = static_cast<size_t>(cloud.dim());
        map_->add(cloud.positions().data() + 3 * r.begin, cloud.embeddings().data() + dim * r.begin,
                  r.size());
        map_->markVisited(position(node), floorGround_[floorOfNode(node)]);
        visited_[static_cast<size_t>(node)] = 1;
    }

    Decision decide(int current) override {
        const auto t0 = std::chrono::steady_clock::now();
        const PlanResult plan = planner_.plan(*map_, position(current));
        Decision d;
        d.info = plan.info;
        d.target = plan.goal.valid() ? nodeNearPoint(current, plan.info.goalPoint)
                                     : nearestUnvisited(current);
        if (d.target < 0) {
            d.stop = true;
            d.info.mode = "stop";
        }
        d.info.milliseconds =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                .count();
        return d;
    }

  private:
    std::vector<ClusterSummary> levels(const Eigen::VectorXf& q) {
        if (use_ == FieldUse::None)
            return std::vector<ClusterSummary>(params_.radii.size(),
                                               queryOnlySummary(q.normalized(), params_.clusters));
        if (use_ == FieldUse::Query) return predictions_.levels(*field_, q, params_);
        Eigen::VectorXf blind = Eigen::VectorXf::Zero(q.size());
        for (const std::string& t : synthCatalogue().targetCategories())
            blind += world_->textQuery(kEncoder, t);
        return predictions_.levels(*field_, blind.normalized(), params_);
    }

    Eigen::Vector3f position(int node) const {
        return world_->graph().position(node).cast<float>();
    }
    size_t floorOfNode(int node) const {
        const auto& floors = world_->floors();
        const int f =
            node < static_cast<int>(floors.size()) ? floors[static_cast<size_t>(node)] : 0;
        return static_cast<size_t>(std::clamp(f, 0, static_cast<int>(floorGround_.size()) - 1));
    }

    /// Ground z per floor, made ascending (floor_grounds.h).
    std::vector<double> floorGrounds() const {
        std::vector<double> cameraZ;
        for (int n = 0; n < world_->graph().nodeCount(); ++n)
            cameraZ.push_back(world_->graph().position(n).z());
        return proreff::floorGrounds(cameraZ, world_->floors(), params_.cameraHeight);
    }

    bool candidate(int current, int node) const {
        return !visited_[static_cast<size_t>(node)] && node != current &&
               std::isfinite(world_->graph().distance(current, node));
    }

    int nodeNearPoint(int current, const Eigen::Vector3f& goal) {
        const auto goalFloor = static_cast<size_t>(map_->floorOf(goal.z()));
        int sameFloor = -1, anyFloor = -1;
        double bestSame = std::numeric_limits<double>::infinity(), bestAny = bestSame;
        for (int n = 0; n < world_->graph().nodeCount(); ++n) {
            if (!candidate(current, n)) continue;
            const Eigen::Vector3f p = position(n);
            if (floorOfNode(n) == goalFloor) {
                const double h = (p.head<2>() - goal.head<2>()).norm();
                if (h < bestSame) bestSame = h, sameFloor = n;
            }
            const double d = (p - goal).norm();
            if (d < bestAny) bestAny = d, anyFloor = n;
        }
        return sameFloor >= 0 ? sameFloor : anyFloor;
    }

    int nearestUnvisited(int current) const {
        int best = -1;
        double bestDistance = std::numeric_limits<double>::infinity();
        const std::vector<double>& row = world_->graph().distanceRow(current);
        for (int n = 0; n < world_->graph().nodeCount(); ++n)
            if (candidate(current, n) && row[static_cast<size_t>(n)] < bestDistance)
                bestDistance = row[static_cast<size_t>(n)], best = n;
        return best;
    }

    AgentParams params_;
    FieldUse use_;
    std::optional<FieldModel> field_;
    PredictionCache predictions_;
    ProreffPlanner planner_;
    const SearchWorld* world_ = nullptr;
    std::optional<SemanticMap> map_;
    std::vector<double> floorGround_;
    std::vector<uint8_t> visited_;
};

}  // namespace

ClusterSummary queryOnlySummary(const Eigen::VectorXf& q, int k) {
    ClusterSummary s;
    s.centroids = q.transpose().replicate(k, 1);
    s.sigma = Eigen::VectorXf::Zero(k);
    s.sizes.assign(size_t(k), 1);
    return s;
}

std::unique_ptr<Agent> createProreffAgent(const AgentParams& params, FieldUse use) {
    if (use == FieldUse::None) return std::make_unique<ProreffAgent>(params, use, std::nullopt);
    if (params.model.empty())
        throw UsageError("the proreff agent needs a trained field (--model MODEL.safetensors)");
    LoadedField loaded = loadField(params.model, kDinoDim, "the synth-dino encoder");
    return std::make_unique<ProreffAgent>(params, use, std::move(loaded));
}

}  // namespace proreff
