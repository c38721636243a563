#pragma once
// The ProReFF decision, on a SemanticMap whose query is the target's DINO-space text embedding q:
// the paper's appendix rule (README, "Object search"), step by step:
//
//  1. Exploit: s* = the best similarity over the map's *unvisited* points; if s* > tau, the goal
//     is that point p* (mode "exploit"; levelCosts stay empty). Visited points never count, so a
//     target seen once does not lock the agent out of the field.
//  2. Explore: for every context level l (radius r_l of params.radii), P_l is the K-means summary
//     (K = clusters) of the field's predictions mu = f(q, v) for sphereOffsets offsets v on a
//     Fibonacci sphere of radius r_l (computed once per (q, r) by PredictionCache). Every
//     unvisited cell with >= K points is summarised by K-means over its points' embeddings
//     (at most params.clusterSampleCap of them, a seeded subsample, which also gives the
//     clusters' sigma)
//     (cached by cell version: only changed cells are reclustered, by default warm-started from
//     the cell's previous centroids, params.warmStart) and scored
//     D_l(c) = angularWasserstein(P_l, C_c) (cached with the cell's clustering: P_l is fixed per
//     episode). levelCosts[l] = min_c D_l(c);
//     runningBest[l] = min over this episode's explore steps (this one included) of levelCosts[l].
//  3. Level: the finest level (smallest radius) with levelCosts[l] <= runningBest[l] + epsilon
//     (its context is still about as good as the best it has seen) -> mode "explore"; if none
//     qualifies, the cell of lowest cost over all levels and all scoreable cells -> mode
//     "fallback". The goal is the unvisited point of the chosen cell (lowest D_l, lowest index
//     on ties) nearest to the agent's position. A cell with fewer than K points is not scored.
//  4. No scoreable cell: no goal point (NaN), mode "fallback"; the agent then goes to the
//     nearest unvisited viewpoint.
// Deterministic: the cell clusterings are seeded by params.seed and the cell key.
#include <Eigen/Core>
#include <map>
#include <utility>
#include <vector>

#include "core/cluster/cluster_summary.h"
#include "core/field/field_model.h"
#include "core/search/agent.h"
#include "core/search/agent_params.h"
#include "core/search/semantic_map.h"

namespace proreff {

/// n offsets on a Fibonacci sphere of the given radius (3 x n; n >= 1).
Eigen::Matrix3Xf fibonacciSphere(int n, double radius);

/// The field's prediction summaries P_l, computed once per (query, radius).
/// The agent's K-means options: K, subsample cap, iteration cap and tolerance from params.
KMeansOptions clusterOptions(const AgentParams& params, uint64_t seed, int threads);

class PredictionCache {
  public:
    /// K-means summary (K = params.clusters, seed params.seed) of f(q, v) over
    /// params.sphereOffsets offsets on a sphere of radius r. Throws UsageError when q's size is
    /// not the field's E, or sphereOffsets < clusters.
    const ClusterSummary& summary(const FieldModel& field, const Eigen::VectorXf& q, double r,
                                  const AgentParams& params);
    /// One summary per params.radii.
    std::vector<ClusterSummary> levels(const FieldModel& field, const Eigen::VectorXf& q,
                                       const AgentParams& params);
    /// Number of summaries computed (cache misses) so far.
    int computed() const { return computed_; }

  private:
    std::map<std::pair<std::vector<float>, double>, ClusterSummary> cache_;
    int computed_ = 0;
};

/// The finest level (smallest radius) with costs[l] <= runningBest[l] + epsilon, or -1 when none
/// qualifies (non-finite costs never do). Sizes must match radii (else UsageError).
int chooseLevel(const std::vector<double>& radii, const std::vector<double>& costs,
                const std::vector<double>& runningBest, double epsilon);

/// The level of the lowest cost (the first of equal ones; 0 for an empty list): with each level's
/// best cell, the lowest cost over all levels and cells.
int lowestLevel(const std::vector<double>& costs);

struct PlanResult {
    DecisionInfo info;  ///< mode, similarity, level, costs, cells (indices = map cell indices)
    MapPointRef goal;   ///< the goal point (invalid: no goal, go to the nearest unvisited node)
};

class ProreffPlanner {
  public:
    /// Throws UsageError when radii is empty, clusters < 1 or epsilon < 0.
    explicit ProreffPlanner(AgentParams params);

    /// A new episode on a new map: the level summaries (one per radius), running best reset to
    /// +inf, the cell cache cleared.
    void reset(std::vector<ClusterSummary> levels);
    /// New level summaries (a new query on the same map): the running best reset to +inf; the
    /// cell clusterings kept (they depend on the embeddings only), their cached scores recomputed
    /// against the new levels. Throws UsageError when the count differs from the radii's.
    void setLevels(std::vector<ClusterSummary> levels);
    /// One decision from `current` (the agent's position). The map needs a query.
    PlanResult plan(const SemanticMap& map, const Eigen::Vector3f& current);

    const std::vector<double>& runningBest() const { return runningBest_; }
    /// Cells clustered by the last plan() / in total since reset().
    int lastReclustered() const { return lastReclustered_; }
    long totalReclustered() const { return totalReclustered_; }
    /// The cached summary of a map cell (null when it has none).
    const ClusterSummary* cellSummary(int cell) const;

  private:
    struct CachedCell {
        uint64_t version = 0;
        bool valid = false;
        ClusterSummary summary;
        std::vector<double> scores;  ///< D_l against each level summary
    };
    void updateCellSummaries(const SemanticMap& map, const std::vector<int>& scoreable);

    AgentParams params_;
    std::vector<ClusterSummary> levels_;
    std::vector<double> runningBest_;
    std::vector<CachedCell> cellCache_;
    int lastReclustered_ = 0;
    long totalReclustered_ = 0;
};

}  // namespace proreff
