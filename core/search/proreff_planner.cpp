#include "core/search/proreff_planner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>

#include "core/cluster/angular_wasserstein.h"
#include "core/errors.h"
#include "core/util/parallel.h"
#include "core/util/rng.h"

namespace proreff {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

uint64_t cellSeed(uint64_t seed, const Eigen::Vector3i& key) {
    uint64_t h = mix64(seed);
    for (int i = 0; i < 3; ++i) h = mix64(h ^ static_cast<uint64_t>(static_cast<uint32_t>(key[i])));
    return h;
}

}  // namespace

KMeansOptions clusterOptions(const AgentParams& p, uint64_t seed, int threads) {
    KMeansOptions o;
    o.k = p.clusters;
    o.seed = seed;
    o.sampleCap = p.clusterSampleCap;
    o.maxIterations = p.clusterIterations;
    o.tolerance = p.clusterTolerance;
    o.threads = threads;
    return o;
}

Eigen::Matrix3Xf fibonacciSphere(int n, double radius) {
    if (n < 1) throw UsageError("fibonacci sphere: needs at least one offset");
    Eigen::Matrix3Xf out(3, n);
    const double golden = M_PI * (3.0 - std::sqrt(5.0));
    for (int i = 0; i < n; ++i) {
        const double z = 1.0 - 2.0 * (i + 0.5) / n, r = std::sqrt(std::max(0.0, 1.0 - z * z));
        out.col(i) << float(radius * r * std::cos(golden * i)),
            float(radius * r * std::sin(golden * i)), float(radius * z);
    }
    return out;
}

const ClusterSummary& PredictionCache::summary(const FieldModel& field, const Eigen::VectorXf& q,
                                               double r, const AgentParams& params) {
    if (q.size() != field.embeddingDim())
        throw UsageError("ProReFF: query has " + std::to_string(q.size()) +
                         " values, the field's embeddings " + std::to_string(field.embeddingDim()));
    if (params.sphereOffsets < params.clusters)
        throw UsageError("ProReFF: sphere offsets (" + std::to_string(params.sphereOffsets) +
                         ") must be at least the number of clusters (" +
                         std::to_string(params.clusters) + ")");
    auto key = std::make_pair(std::vector<float>(q.data(), q.data() + q.size()), r);
    auto it = cache_.find(key);
    if (it != cache_.end()) return it->second;
    Eigen::MatrixXf mu;
    Eigen::VectorXf var;
    field.predict(q.data(), fibonacciSphere(params.sphereOffsets, r), mu, var);
    const KMeansOptions o = clusterOptions(params, params.seed, params.threads);
    ++computed_;
    // mu is E x n column-major: each column (one prediction) is a contiguous row of E floats.
    return cache_
        .emplace(std::move(key), summarize(mu.data(), size_t(mu.cols()), int(mu.rows()), o))
        .first->second;
}

std::vector<ClusterSummary> PredictionCache::levels(const FieldModel& field,
                                                    const Eigen::VectorXf& q,
                                                    const AgentParams& params) {
    std::vector<ClusterSummary> out;
    for (double r : params.radii) out.push_back(summary(field, q, r, params));
    return out;
}

int chooseLevel(const std::vector<double>& radii, const std::vector<double>& costs,
                const std::vector<double>& runningBest, double epsilon) {
    if (costs.size() != radii.size() || runningBest.size() != radii.size())
        throw UsageError("ProReFF: one cost and one running best per level expected");
    int best = -1;
    for (size_t l = 0; l < radii.size(); ++l) {
        if (!std::isfinite(costs[l]) || !(costs[l] <= runningBest[l] + epsilon)) continue;
        if (best < 0 || radii[l] < radii[static_cast<size_t>(best)]) best = static_cast<int>(l);
    }
    return best;
}

int lowestLevel(const std::vector<double>& costs) {
    int best = 0;
    for (size_t l = 1; l < costs.size(); ++l)
        if (costs[l] < costs[static_cast<size_t>(best)]) best = static_cast<int>(l);
    return best;
}

ProreffPlanner::ProreffPlanner(AgentParams params) : params_(std::move(params)) {
    if (params_.radii.empty()) throw UsageError("ProReFF: at least one context radius needed");
    if (params_.clusters < 1) throw UsageError("ProReFF: clusters must be >= 1");
    if (!(params_.epsilon >= 0)) throw UsageError("ProReFF: epsilon must be >= 0");
    runningBest_.assign(params_.radii.size(), kInf);
}

void ProreffPlanner::reset(std::vector<ClusterSummary> levels) {
    if (levels.size() != params_.radii.size())
        throw UsageError("ProReFF: one prediction summary per context radius expected");
    levels_ = std::move(levels);
    runningBest_.assign(params_.radii.size(), kInf);
    cellCache_.clear();
    lastReclustered_ = 0;
    totalReclustered_ = 0;
}

void ProreffPlanner::setLevels(std::vector<ClusterSummary> levels) {
    if (levels.size() != params_.radii.size())
        throw UsageError("ProReFF: one prediction summary per context radius expected");
    levels_ = std::move(levels);
    runningBest_.assign(params_.radii.size(), kInf);
    for (CachedCell& c : cellCache_) {
        if (!c.valid) continue;
        c.scores.resize(levels_.size());
        for (size_t l = 0; l < levels_.size(); ++l)
            c.scores[l] = angularWasserstein(levels_[l], c.summary);
    }
}

const ClusterSummary* ProreffPlanner::cellSummary(int cell) const {
    if (cell < 0 || cell >= static_cast<int>(cellCache_.size())) return nullptr;
    const CachedCell& c = cellCache_[static_cast<size_t>(cell)];
    return c.valid ? &c.summary : nullptr;
}

void ProreffPlanner::updateCellSummaries(const SemanticMap& map,
                                         const std::vector<int>& scoreable) {
    if (cellCache_.size() < map.cells().size()) cellCache_.resize(map.cells().size());
    std::vector<int> stale;
    for (int c : scoreable) {
        const CachedCell& cached = cellCache_[static_cast<size_t>(c)];
        if (!cached.valid || cached.version != map.cells()[static_cast<size_t>(c)].version)
            stale.push_back(c);
    }
    // Several stale cells: one cell per worker, largest first (the workers finish together);
    // a single one: K-means uses every thread (each bounded by params.threads).
    std::stable_sort(stale.begin(), stale.end(), [&](int a, int b) {
        return map.cells()[static_cast<size_t>(a)].size() >
               map.cells()[static_cast<size_t>(b)].size();
    });
    const int inner = stale.size() > 1 ? 1 : params_.threads;
    parallelFor(
        stale.size(),
        [&](size_t i) {
            const int c = stale[i];
            const MapCell& cell = map.cells()[static_cast<size_t>(c)];
            KMeansOptions o = clusterOptions(params_, cellSeed(params_.seed, cell.key), inner);
            o.assignAll = false;  // sigma from the clustered sample: no pass over every point
            CachedCell& out = cellCache_[static_cast<size_t>(c)];
            if (params_.warmStart && out.valid) o.initialCentroids = out.summary.centroids;
            out.summary = summarize(cell.embeddings.data(), size_t(cell.size()), map.dim(), o);
            out.scores.resize(levels_.size());
            for (size_t l = 0; l < levels_.size(); ++l)
                out.scores[l] = angularWasserstein(levels_[l], out.summary);
            out.version = cell.version;
            out.valid = true;
        },
        params_.threads);
    lastReclustered_ = static_cast<int>(stale.size());
    totalReclustered_ += lastReclustered_;
}

PlanResult ProreffPlanner::plan(const SemanticMap& map, const Eigen::Vector3f& current) {
    if (levels_.size() != params_.radii.size())
        throw UsageError("ProReFF: plan() before reset() with the level summaries");
    const auto t0 = std::chrono::steady_clock::now();
    PlanResult out;
    DecisionInfo& info = out.info;
    const size_t L = params_.radii.size();
    const auto& cells = map.cells();
    info.bestSimilarity = map.bestUnvisitedSimilarity();  // s*: unvisited points only
    lastReclustered_ = 0;

    info.cells.resize(cells.size());
    for (size_t c = 0; c < cells.size(); ++c) {
        info.cells[c].center = cells[c].center;
        info.cells[c].points = cells[c].size();
        info.cells[c].visited = map.cellVisited(static_cast<int>(c));
    }

    if (map.hasQuery() && info.bestSimilarity > params_.tau) {
        info.mode = "exploit";
        out.goal = map.mostSimilarUnvisited();
    } else {
        std::vector<int> scoreable;
        for (size_t c = 0; c < cells.size(); ++c)
            if (!info.cells[c].visited && cells[c].size() >= params_.clusters)
                scoreable.push_back(static_cast<int>(c));
        updateCellSummaries(map, scoreable);
        info.levelCosts.assign(L, kInf);
        std::vector<int> bestCell(L, -1);
        for (int c : scoreable) {
            auto& score = info.cells[static_cast<size_t>(c)].score;
            score = cellCache_[static_cast<size_t>(c)].scores;
            for (size_t l = 0; l < L; ++l) {
                if (score[l] < info.levelCosts[l]) {
                    info.levelCosts[l] = score[l];
                    bestCell[l] = c;
                }
            }
        }
        for (size_t l = 0; l < L; ++l)
            runningBest_[l] = std::min(runningBest_[l], info.levelCosts[l]);
        info.runningBest = runningBest_;
        if (scoreable.empty()) {
            info.mode = "fallback";
        } else {
            int level = chooseLevel(params_.radii, info.levelCosts, runningBest_, params_.epsilon);
            info.mode = "explore";
            if (level < 0) {  // the lowest cost over every level and every scoreable cell
                level = lowestLevel(info.levelCosts);
                info.mode = "fallback";
            }
            info.level = level;
            info.chosenCell = bestCell[static_cast<size_t>(level)];
            const MapCell& cell = cells[static_cast<size_t>(info.chosenCell)];
            float bestDistance = std::numeric_limits<float>::infinity();
            for (int i = 0; i < cell.size(); ++i) {
                if (cell.visited[static_cast<size_t>(i)]) continue;
                const float d = (cell.position(i) - current).squaredNorm();
                if (d < bestDistance) {
                    bestDistance = d;
                    out.goal = {info.chosenCell, i};
                }
            }
        }
    }
    if (out.goal.valid())
        info.goalPoint = cells[static_cast<size_t>(out.goal.cell)].position(out.goal.index);
    info.milliseconds =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    return out;
}

}  // namespace proreff
