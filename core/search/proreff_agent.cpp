// The ProReFF agent: a SemanticMap of the dino role's observations, the ProreffPlanner's decision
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
#include <cstdio>
#include <limits>
#include <mutex>
#include <optional>
#include <set>

#include "core/errors.h"
#include "core/features/encoder_role.h"
#include "core/field/ceiling_table.h"
#include "core/field/field_io.h"
#include "core/search/floor_grounds.h"
#include "core/search/map_options.h"
#include "core/search/proreff_agent.h"
#include "core/search/proreff_planner.h"
#include "core/search/search_world.h"
#include "core/search/shell_samples.h"

namespace proreff {
namespace {

constexpr const char* kEncoder = kDinoRole;

class ProreffAgent final : public Agent {
  public:
    ProreffAgent(const AgentParams& params, FieldUse use, std::optional<LoadedField> loaded,
                 std::optional<CeilingTable> ceiling = std::nullopt)
        : params_(params), use_(use), planner_(params), ceiling_(std::move(ceiling)) {
        if (loaded) field_ = std::move(loaded->field);
    }

    std::string name() const override {
        switch (use_) {
            case FieldUse::Query:
                return "proreff";
            case FieldUse::Blind:
                return "proreff-blind";
            case FieldUse::None:
                return "proreff-nofield";
            case FieldUse::Empirical:
                return "proreff-empirical";
            case FieldUse::Truth:
                return "proreff-gt";
        }
        return "proreff";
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
        if (ceiling_ && cloud.dim() != ceiling_->dim)
            throw DataError(params_.empiricalTable, "its embedding width " +
                                                        std::to_string(ceiling_->dim) +
                                                        " differs from the " + kEncoder +
                                                        " cloud's " + std::to_string(cloud.dim()));
        const NavGraph& graph = world_->graph();
        visited_.assign(static_cast<size_t>(graph.nodeCount()), 0);
        floorGround_ = floorGrounds();
        map_.emplace(cloud.dim(), semanticMapOptions(params_, floorGround_));
        const Eigen::VectorXf& q = world_->textQuery(kEncoder, context.challenge->target);
        map_->setQuery(q);
        AgentParams episode = params_;
        episode.seed = context.seed;
        planner_ = ProreffPlanner(episode);
        planner_.reset(levels(q, context.challenge->target, episode.seed));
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
    std::vector<ClusterSummary> levels(const Eigen::VectorXf& q, const std::string& target,
                                       uint64_t seed) {
        if (use_ == FieldUse::None)
            return std::vector<ClusterSummary>(params_.radii.size(),
                                               queryOnlySummary(q.normalized(), params_.clusters));
        if (use_ == FieldUse::Query) return predictions_.levels(*field_, q, params_);
        if (use_ == FieldUse::Empirical || use_ == FieldUse::Truth)
            return ceilingLevels(q, target, seed);
        Eigen::VectorXf blind = Eigen::VectorXf::Zero(q.size());
        const std::vector<std::string>& own = world_->profile().targetNames();
        for (const std::string& t : own.empty() ? world_->targetCategories() : own)
            blind += world_->textQuery(kEncoder, t);
        return predictions_.levels(*field_, blind.normalized(), params_);
    }

    /// The ceilings' summaries of `target`; proreff-nofield's when there is nothing measured of
    /// it (a field trained there never saw it in context), said once per process and target.
    std::vector<ClusterSummary> ceilingLevels(const Eigen::VectorXf& q, const std::string& target,
                                              uint64_t seed) {
        std::string missing;
        if (use_ == FieldUse::Empirical) {
            const auto it = ceiling_->levels.find(target);
            if (it != ceiling_->levels.end()) return it->second;
            missing = ceiling_->file.string() + " (measured on " + ceiling_->source + ")";
        } else {
            const std::pair<std::string, std::string> key{world_->scan(), target};
            if (truthKey_ != key) {
                ShellOptions o;
                o.radii = params_.radii;
                truthSamples_.emplace(world_->cloud(kEncoder).dim(), o);
                truthSamples_->addWorld(*world_, kEncoder, {target});
                truthKey_ = key;
            }
            std::vector<ClusterSummary> out;
            const KMeansOptions kmeans = clusterOptions(params_, seed, params_.threads);
            for (size_t l = 0; l < params_.radii.size(); ++l)
                if (truthSamples_->pairs(target, l) >= size_t(params_.clusters))
                    out.push_back(truthSamples_->summary(target, l, kmeans));
            if (out.size() == params_.radii.size()) return out;
            missing = world_->scan() + "'s own cloud";
        }
        static std::mutex mutex;
        static std::set<std::string> said;
        std::lock_guard lock(mutex);
        if (said.insert(name() + ":" + target).second)
            std::fprintf(stderr,
                         "warning: %s: too few samples of '%s' in %s: it uses the query alone, "
                         "as proreff-nofield\n",
                         name().c_str(), target.c_str(), missing.c_str());
        return std::vector<ClusterSummary>(params_.radii.size(),
                                           queryOnlySummary(q.normalized(), params_.clusters));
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
    std::optional<CeilingTable> ceiling_;
    std::optional<ShellSampler> truthSamples_;
    std::pair<std::string, std::string> truthKey_;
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
    if (use == FieldUse::None || use == FieldUse::Truth)
        return std::make_unique<ProreffAgent>(params, use, std::nullopt);
    if (use == FieldUse::Empirical) {
        if (params.empiricalTable.empty())
            throw UsageError(
                "proreff-empirical needs the ceiling's table (--empirical FILE, "
                "written by `proreff ceiling`)");
        CeilingTable table = readCeilingTable(params.empiricalTable);
        if (table.radii != params.radii || table.clusters != params.clusters)
            throw UsageError(params.empiricalTable +
                             " was measured at other level radii or K than this search's "
                             "(--radii, --clusters): measure it again with `proreff ceiling`");
        return std::make_unique<ProreffAgent>(params, use, std::nullopt, std::move(table));
    }
    if (params.model.empty())
        throw UsageError("the proreff agent needs a trained field (--model MODEL.safetensors)");
    LoadedField loaded = loadField(params.model);  // its width is checked against the cloud's
    return std::make_unique<ProreffAgent>(params, use, std::move(loaded));
}

}  // namespace proreff
