// proreff bench decision [--points 500000] [--steps 20] [--observation 24642] [--dim 768]
// [--voxel 0.10] [--seed S]: a synthetic semantic map of N points (unit embeddings clustered
// around 24 "object" directions, each room favouring a few, spread over a two-storey building
// of 8 x 6 rooms of 3 x 3 m, i.e. ~96 cells), then `steps` ProReFF decisions; before each, one
// new observation (~25k points: an 18-image spin at grid 37, within 4 m of a viewpoint walking
// through the building) is added and its viewpoint marked visited. The field is a random-weight
// FieldModel (E = dim); its sphere predictions are summarised once, before timing. Prints one
// JSON line: decision ms (median, p90; plan() alone), step ms (add + visit + decide), points,
// cells, reclustered cells per step, map memory.
#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <vector>

#include "app/bench.h"
#include "app/option_checks.h"
#include "core/io/float16.h"
#include "core/search/map_options.h"
#include "core/search/proreff_planner.h"
#include "core/util/rng.h"

namespace proreff::app {
namespace {

struct Options {
    size_t points = 500000;
    int steps = 20;
    size_t observation = 18 * 37 * 37;
    int dim = 768;
    double voxel = 0.10;
    uint64_t seed = 1;
    AgentParams agent;  ///< cluster options from the flags
};

constexpr int kObjects = 24, kRoomsX = 8, kRoomsY = 6, kFloors = 2;
constexpr double kRoom = 3.0, kStorey = 3.0;

/// Embedding generator: object directions plus noise drawn from a fixed pool (fast for 500k x E).
class Embeddings {
  public:
    Embeddings(int dim, Rng& rng) : dim_(dim) {
        auto gaussian = [&](std::vector<float>& v, double sd) {
            for (float& x : v) x = static_cast<float>(rng.normal(0, sd));
        };
        objects_.resize(size_t(kObjects) * dim);
        gaussian(objects_, 1.0 / std::sqrt(double(dim)));
        noise_.resize(size_t(kPool) * dim);
        gaussian(noise_, 0.8 / std::sqrt(double(dim)));
    }
    /// A float16 row near one of the room's objects.
    void draw(Rng& rng, int room, uint16_t* out, std::vector<float>& scratch) const {
        const int object = (room * 5 + rng.uniformInt(0, 3)) % kObjects;
        const float* o = objects_.data() + size_t(object) * dim_;
        const float* n = noise_.data() + size_t(rng.uniformInt(0, kPool - 1)) * dim_;
        const float sign = rng.chance(0.5) ? 1.f : -1.f;
        scratch.resize(size_t(dim_));
        double n2 = 0;
        for (int e = 0; e < dim_; ++e) {
            scratch[size_t(e)] = o[e] + sign * n[e];
            n2 += double(scratch[size_t(e)]) * scratch[size_t(e)];
        }
        const auto inv = static_cast<float>(1.0 / std::sqrt(n2));
        for (float& x : scratch) x *= inv;
        floatsToHalves(scratch.data(), out, size_t(dim_));
    }

  private:
    static constexpr int kPool = 4096;
    int dim_;
    std::vector<float> objects_, noise_;
};

int roomOf(double x, double y, double z) {
    const int ix = std::clamp(int(x / kRoom), 0, kRoomsX - 1);
    const int iy = std::clamp(int(y / kRoom), 0, kRoomsY - 1);
    const int f = std::clamp(int(z / kStorey), 0, kFloors - 1);
    return (f * kRoomsY + iy) * kRoomsX + ix;
}

/// n points uniform within `radius` (horizontally) of (cx, cy) on floor f, inside the building.
void observation(Rng& rng, const Embeddings& emb, int dim, size_t n, double cx, double cy, int f,
                 double radius, std::vector<float>& pos, std::vector<uint16_t>& halves) {
    pos.resize(3 * n);
    halves.resize(n * size_t(dim));
    std::vector<float> scratch;
    for (size_t i = 0; i < n; ++i) {
        const double a = rng.uniform(0, 2 * M_PI), r = radius * std::sqrt(rng.uniform());
        const double x = std::clamp(cx + r * std::cos(a), 0.0, kRoomsX * kRoom - 1e-3);
        const double y = std::clamp(cy + r * std::sin(a), 0.0, kRoomsY * kRoom - 1e-3);
        const double z = f * kStorey + rng.uniform(0, 2.6);
        pos[3 * i] = float(x), pos[3 * i + 1] = float(y), pos[3 * i + 2] = float(z);
        emb.draw(rng, roomOf(x, y, z), halves.data() + i * size_t(dim), scratch);
    }
}

double percentile(std::vector<double> v, double p) {
    std::sort(v.begin(), v.end());
    return v[std::min(v.size() - 1, size_t(p * double(v.size() - 1) + 0.5))];
}

void run(const Options& o) {
    Rng rng(o.seed);
    const Embeddings emb(o.dim, rng);
    AgentParams params = o.agent;
    params.voxel = o.voxel;
    params.seed = o.seed;
    std::vector<double> floorHeights;
    for (int f = 0; f < kFloors; ++f) floorHeights.push_back(f * kStorey);
    SemanticMap map(o.dim, semanticMapOptions(params, floorHeights));

    std::vector<float> pos;
    std::vector<uint16_t> halves;
    const auto tBuild = std::chrono::steady_clock::now();
    while (map.size() < o.points) {  // whole-building batches until the map holds N points
        const size_t n = std::min<size_t>(50000, o.points - map.size());
        pos.resize(3 * n);
        halves.resize(n * size_t(o.dim));
        std::vector<float> scratch;
        for (size_t i = 0; i < n; ++i) {
            const double x = rng.uniform(0, kRoomsX * kRoom), y = rng.uniform(0, kRoomsY * kRoom);
            const int f = rng.uniformInt(0, kFloors - 1);
            const double z = f * kStorey + rng.uniform(0, 2.6);
            pos[3 * i] = float(x), pos[3 * i + 1] = float(y), pos[3 * i + 2] = float(z);
            emb.draw(rng, roomOf(x, y, z), halves.data() + i * size_t(o.dim), scratch);
        }
        map.add(pos.data(), halves.data(), n);
    }
    const double buildS = secondsSince(tBuild);

    const FieldModel field(o.dim, uint32_t(o.seed));
    Eigen::VectorXf q(o.dim);
    for (int e = 0; e < o.dim; ++e) q(e) = float(rng.normal(0, 1));
    q.normalize();
    map.setQuery(q);
    params.tau = 2.0;  // never exploit: every decision does the full exploration work
    PredictionCache predictions;
    const auto tPred = std::chrono::steady_clock::now();
    ProreffPlanner planner(params);
    planner.reset(predictions.levels(field, q, params));
    const double predictionMs = 1e3 * secondsSince(tPred);

    const auto tFirst = std::chrono::steady_clock::now();
    planner.plan(map, {1.5f, 1.5f, 1.5f});  // clusters every cell once
    const double firstMs = 1e3 * secondsSince(tFirst);
    const int firstReclustered = planner.lastReclustered();

    std::vector<double> decisionMs, stepMs, cpuMs, addCpuMs, planCpuMs, reclustered;
    double x = 1.5, y = 1.5;
    int floor = 0;
    for (int s = 0; s < o.steps; ++s) {  // a walk: 2 m steps along the rooms, then upstairs
        x += 2.0;
        if (x > kRoomsX * kRoom) x = 1.5, y += 3.0;
        if (y > kRoomsY * kRoom) y = 1.5, floor = (floor + 1) % kFloors;
        observation(rng, emb, o.dim, o.observation, x, y, floor, 4.0, pos, halves);
        const double c0 = cpuSeconds();
        const auto t0 = std::chrono::steady_clock::now();
        map.add(pos.data(), halves.data(), o.observation);
        const Eigen::Vector3f at(float(x), float(y), float(floor * kStorey + 1.5));
        map.markVisited(at, floor * kStorey);
        const auto t1 = std::chrono::steady_clock::now();
        const double c1 = cpuSeconds();
        const PlanResult r = planner.plan(map, at);
        addCpuMs.push_back(1e3 * (c1 - c0));
        planCpuMs.push_back(1e3 * (cpuSeconds() - c1));
        decisionMs.push_back(1e3 * secondsSince(t1));
        stepMs.push_back(1e3 * secondsSince(t0));
        cpuMs.push_back(1e3 * (cpuSeconds() - c0));
        reclustered.push_back(planner.lastReclustered());
        if (r.info.cells.size() != map.cells().size()) fmt::print(stderr, "cell count mismatch\n");
    }
    fmt::print(
        "{{\"bench\":\"decision\",\"points\":{},\"added\":{},\"voxel\":{},\"dim\":{},\"cells\":{},"
        "\"steps\":{},\"observation\":{},\"sample_cap\":{},\"tolerance\":{},\"warm_start\":{},"
        "\"decision_ms_median\":{:.2f},\"decision_ms_p90\":{:.2f},"
        "\"decision_cpu_ms_median\":{:.2f},\"step_ms_median\":{:.2f},\"step_cpu_ms_median\":{:.2f},"
        "\"add_cpu_ms_median\":{:.2f},"
        "\"reclustered_per_step\":{:.2f},\"first_decision_ms\":{:.1f},"
        "\"first_reclustered\":{},\"predictions_ms\":{:.1f},\"map_mib\":{:.1f},"
        "\"build_s\":{:.1f}}}\n",
        map.size(), map.addedPoints(), o.voxel, o.dim, map.cells().size(), o.steps, o.observation,
        params.clusterSampleCap, params.clusterTolerance, params.warmStart,
        percentile(decisionMs, 0.5), percentile(decisionMs, 0.9), percentile(planCpuMs, 0.5),
        percentile(stepMs, 0.5), percentile(cpuMs, 0.5), percentile(addCpuMs, 0.5),
        [&] {
            double t = 0;
            for (double r : reclustered) t += r;
            return t / double(reclustered.size());
        }(),
        firstMs, firstReclustered, predictionMs, double(map.memoryBytes()) / (1 << 20), buildS);
}

void setup(CLI::App& bench) {
    auto* cmd = bench.add_subcommand(
        "decision", "ProReFF decisions on a synthetic semantic map (one observation per step)");
    auto o = std::make_shared<Options>();
    addInt(*cmd, "--points", o->points, 1, 10000000,
           "Map points before the timed steps (default 500000)");
    addInt(*cmd, "--steps", o->steps, 1, 100000, "Timed decisions (default 20)");
    addInt(*cmd, "--observation", o->observation, 1, 1000000,
           "Points per observation (default 24642: 18 images at grid 37)");
    addInt(*cmd, "--dim", o->dim, 1, 8192, "Embedding width (default 768)");
    addReal(*cmd, "--voxel", o->voxel, 0, 100, false, false,
            "Map voxel in metres, 0 keeps every point (default 0.10)");
    addSeed(*cmd, "--seed", o->seed, "Seed of the map, field and clustering (default 1)");
    addInt(*cmd, "--sample-cap", o->agent.clusterSampleCap, 1, kMaxCount,
           "K-means subsample cap per cell");
    addReal(*cmd, "--tolerance", o->agent.clusterTolerance, 0, 1, false, false,
            "K-means stop: share of points moved");
    addBool(*cmd, "--warm-start", o->agent.warmStart, "Recluster from the last centroids (1/0)");
    cmd->callback([o] { run(*o); });
}

}  // namespace
PROREFF_BENCH(decision, setup);
}  // namespace proreff::app
