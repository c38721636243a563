// proreff bench query: one field query against a sphere of offsets (the search agent's call).
#include <fmt/core.h>

#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <random>

#include "app/bench.h"
#include "app/option_checks.h"
#include "core/field/field_model.h"

namespace proreff::app {
namespace {

/// Process CPU time (user + system) in seconds: with other jobs on the machine, triplets per
/// CPU-second x threads estimates the unloaded speed.
struct Options {
    int offsets = 1000;
    int repeats = 50;
    int dim = 768;
};

void run(const Options& o) {
    FieldModel field(o.dim, 1);
    std::mt19937 rng(3);
    std::normal_distribution<float> gauss(0.f, 1.f);
    Eigen::VectorXf q(o.dim);
    for (int e = 0; e < o.dim; ++e) q(e) = gauss(rng);
    q.normalize();
    Eigen::Matrix3Xf offsets(3, o.offsets);
    const double golden = M_PI * (3.0 - std::sqrt(5.0));
    for (int i = 0; i < o.offsets; ++i) {  // Fibonacci sphere of radius 1 m
        const double z = 1.0 - 2.0 * (i + 0.5) / o.offsets, r = std::sqrt(1.0 - z * z);
        offsets.col(i) << float(r * std::cos(golden * i)), float(r * std::sin(golden * i)),
            float(z);
    }
    Eigen::MatrixXf mu;
    Eigen::VectorXf var;
    field.predict(q.data(), offsets, mu, var);  // warm-up
    const double c0 = cpuSeconds();
    const auto t0 = std::chrono::steady_clock::now();
    for (int r = 0; r < o.repeats; ++r) field.predict(q.data(), offsets, mu, var);
    const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double cpu = cpuSeconds() - c0;
    fmt::print(
        "{{\"bench\":\"query\",\"ms_per_query\":{:.3f},\"offsets\":{},\"dim\":{},"
        "\"cpu_ms_per_query\":{:.3f}}}\n",
        1000.0 * sec / o.repeats, o.offsets, o.dim, 1000.0 * cpu / o.repeats);
}

void setup(CLI::App& bench) {
    auto* cmd = bench.add_subcommand("query", "Field inference: one query, many offsets");
    auto o = std::make_shared<Options>();
    addInt(*cmd, "--offsets", o->offsets, 1, 1000000, "Offsets per query");
    addInt(*cmd, "--repeats", o->repeats, 1, 1000000, "Timed queries");
    addInt(*cmd, "--dim", o->dim, 1, 8192, "Embedding size E");
    cmd->callback([o] { run(*o); });
}

}  // namespace
PROREFF_BENCH(query, setup);
}  // namespace proreff::app
