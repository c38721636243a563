// proreff bench cluster [--points 20000] [--dim 768] [--k 10] [--seed S] [--sample-cap M]
// [--repeats R] [--threads T] [--f16] [--warm-start]: two random sets of clustered unit vectors (K
// planted directions, each point a centre plus Gaussian noise of about 45 degrees, set B's centres
// rotated away from A's), then times summarize(A), summarize(B) and angularWasserstein(A, B). Each
// figure is the median over the repeats (after one untimed warm-up). Prints one JSON line.
#include <fmt/core.h>

#include <time.h>
#include <algorithm>

#include <chrono>
#include <cmath>
#include <memory>
#include <thread>
#include <vector>

#include "app/bench.h"
#include "app/option_checks.h"
#include "core/cluster/angular_wasserstein.h"
#include "core/io/float16.h"
#include "core/util/rng.h"

namespace proreff::app {
namespace {

struct Options {
    size_t points = 20000;
    int dim = 768;
    int k = 10;
    uint64_t seed = 1;
    size_t sampleCap = 4096;
    int repeats = 5;
    int threads = 0;
    bool f16 = false;
    bool warmStart = false;
};

std::vector<float> unitGaussian(Rng& rng, int dim) {
    std::vector<float> v(static_cast<size_t>(dim));
    double norm2 = 0;
    for (float& x : v) {
        x = static_cast<float>(rng.normal(0, 1));
        norm2 += static_cast<double>(x) * x;
    }
    const auto inv = static_cast<float>(1.0 / std::sqrt(norm2));
    for (float& x : v) x *= inv;
    return v;
}

/// n x dim unit rows around k centres; tilt in [0, 1] mixes each centre with a random direction.
std::vector<float> clusteredSet(Rng& rng, const std::vector<std::vector<float>>& centres, size_t n,
                                int dim, double tilt) {
    std::vector<std::vector<float>> c = centres;
    for (auto& ci : c) {
        const std::vector<float> r = unitGaussian(rng, dim);
        double norm2 = 0;
        for (int e = 0; e < dim; ++e) {
            ci[e] = static_cast<float>((1 - tilt) * ci[e] + tilt * r[e]);
            norm2 += static_cast<double>(ci[e]) * ci[e];
        }
        for (float& x : ci) x = static_cast<float>(x / std::sqrt(norm2));
    }
    const double noise = 1.0 / std::sqrt(static_cast<double>(dim));  // |noise| ~ 1: ~45 deg
    std::vector<float> rows(n * static_cast<size_t>(dim));
    for (size_t i = 0; i < n; ++i) {
        const std::vector<float>& ci = c[i % c.size()];
        float* x = rows.data() + i * static_cast<size_t>(dim);
        double norm2 = 0;
        for (int e = 0; e < dim; ++e) {
            x[e] = static_cast<float>(ci[e] + rng.normal(0, noise));
            norm2 += static_cast<double>(x[e]) * x[e];
        }
        const auto inv = static_cast<float>(1.0 / std::sqrt(norm2));
        for (int e = 0; e < dim; ++e) x[e] *= inv;
    }
    return rows;
}

double msSince(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

/// CPU time of the whole process (all threads), in ms: with other processes sharing the cores
/// it shows the work done, where wall time also counts the waits for a core.
double processCpuMs() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) * 1e-6;
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

void run(const Options& o) {
    Rng rng(o.seed);
    std::vector<std::vector<float>> centres;
    for (int j = 0; j < o.k; ++j) centres.push_back(unitGaussian(rng, o.dim));
    const std::vector<float> a = clusteredSet(rng, centres, o.points, o.dim, 0.0);
    const std::vector<float> b = clusteredSet(rng, centres, o.points, o.dim, 0.3);
    std::vector<uint16_t> ha, hb;
    if (o.f16) {
        ha.resize(a.size());
        hb.resize(b.size());
        floatsToHalves(a.data(), ha.data(), a.size());
        floatsToHalves(b.data(), hb.data(), b.size());
    }
    KMeansOptions options;
    options.k = o.k;
    options.seed = o.seed;
    options.sampleCap = o.sampleCap;
    options.threads = o.threads;
    KMeansOptions optionsA = options, optionsB = options;  // warm starts differ per set
    auto summary = [&](const std::vector<float>& f, const std::vector<uint16_t>& h,
                       const KMeansOptions& ko) {
        return o.f16 ? summarize(h.data(), o.points, o.dim, ko)
                     : summarize(f.data(), o.points, o.dim, ko);
    };

    std::vector<double> msA, msB, msD, msTotal, cpuTotal;
    double d = 0;
    int itA = 0, itB = 0;
    for (int r = -1; r < o.repeats; ++r) {
        const double cpu0 = processCpuMs();
        const auto t0 = std::chrono::steady_clock::now();
        const ClusterSummary sa = summary(a, ha, optionsA);
        const double ta = msSince(t0);
        const auto t1 = std::chrono::steady_clock::now();
        const ClusterSummary sb = summary(b, hb, optionsB);
        const double tb = msSince(t1);
        const auto t2 = std::chrono::steady_clock::now();
        d = angularWasserstein(sa, sb);
        const double td = msSince(t2);
        const double total = msSince(t0), cpu = processCpuMs() - cpu0;
        if (r < 0) {  // warm-up; also report the iteration counts
            itA = sphericalKMeans(a.data(), o.points, o.dim, options).iterations;
            itB = sphericalKMeans(b.data(), o.points, o.dim, options).iterations;
            if (o.warmStart) {
                optionsA.initialCentroids = sa.centroids;
                optionsB.initialCentroids = sb.centroids;
            }
            continue;
        }
        msA.push_back(ta);
        msB.push_back(tb);
        msD.push_back(td);
        msTotal.push_back(total);
        cpuTotal.push_back(cpu);
    }
    fmt::print(
        "{{\"bench\":\"cluster\",\"points\":{},\"dim\":{},\"k\":{},\"dtype\":\"{}\","
        "\"sample_cap\":{},\"threads\":{},\"repeats\":{},\"summarize_a_ms\":{:.3f},"
        "\"summarize_b_ms\":{:.3f},\"distance_ms\":{:.4f},\"total_ms\":{:.3f},\"total_cpu_ms\":{:."
        "3f},"
        "\"iterations_a\":{},\"iterations_b\":{},\"warm_start\":{},\"D\":{:.6f}}}\n",
        o.points, o.dim, o.k, o.f16 ? "float16" : "float32", o.sampleCap,
        o.threads > 0 ? static_cast<unsigned>(o.threads)
                      : std::max(1u, std::thread::hardware_concurrency()),
        o.repeats, median(msA), median(msB), median(msD), median(msTotal), median(cpuTotal), itA,
        itB, o.warmStart, d);
}

void setup(CLI::App& bench) {
    auto* cmd = bench.add_subcommand(
        "cluster", "Spherical K-means summaries of two embedding sets and their distance");
    auto o = std::make_shared<Options>();
    addInt(*cmd, "--points", o->points, 1, 10000000, "Points per set (default 20000)");
    addInt(*cmd, "--dim", o->dim, 1, 8192, "Embedding width (default 768)");
    addInt(*cmd, "--k", o->k, 1, 100000, "Clusters, planted and fitted (default 10)");
    addSeed(*cmd, "--seed", o->seed, "Seed of the data and the clustering (default 1)");
    addInt(*cmd, "--sample-cap", o->sampleCap, 0, kMaxCount,
           "K-means subsample cap (default 4096; 0 = all)");
    addInt(*cmd, "--repeats", o->repeats, 1, 10000,
           "Timed repeats; medians are reported (default 5)");
    addInt(*cmd, "--threads", o->threads, 0, kMaxThreads,
           "Worker threads (default 0: hardware threads)");
    cmd->add_flag("--f16", o->f16, "Cluster float16 copies of the sets (block conversion path)");
    cmd->add_flag("--warm-start", o->warmStart,
                  "Start each timed clustering from the warm-up's centroids (as the agent "
                  "reclusters a changed cell)");
    cmd->callback([o] { run(*o); });
}

}  // namespace
PROREFF_BENCH(cluster, setup);
}  // namespace proreff::app
