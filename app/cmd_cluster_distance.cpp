// proreff cluster-distance A.npy B.npy [--k 10] [--seed S] [--sample-cap M] [--restarts R]
// [--json]: the angular Wasserstein distance (core/cluster/angular_wasserstein.h) between two
// sets of embeddings, each a float16 or float32 [n, E] .npy file clustered by spherical K-means.
#include <fmt/core.h>

#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "app/commands.h"
#include "app/option_checks.h"
#include "core/cluster/angular_wasserstein.h"
#include "core/errors.h"
#include "core/io/npy.h"

namespace proreff::app {
namespace {

struct Options {
    std::string a, b;
    int k = 10;
    uint64_t seed = 0;
    size_t sampleCap = 4096;
    int maxIterations = 50;
    int restarts = 1;
    bool json = false;
};

NpyArray readEmbeddings(const std::string& path) {
    NpyArray array = readNpy(path);
    if (array.dtype() != DType::F16 && array.dtype() != DType::F32)
        throw DataError(
            path, "embeddings: expected float16 or float32 [n, E], found " + array.describe());
    expectShape(array, array.dtype(), {-1, -1}, "embeddings");
    if (array.shape()[0] == 0 || array.shape()[1] == 0)
        throw DataError(path,
                        "embeddings: the file holds no embeddings (" + array.describe() + ")");
    return array;
}

ClusterSummary summarizeFile(const NpyArray& array, const KMeansOptions& options) {
    const size_t n = array.shape()[0];
    const int e = static_cast<int>(array.shape()[1]);
    if (static_cast<size_t>(options.k) > n)
        throw DataError(array.source(), "K = " + std::to_string(options.k) +
                                            " is larger than the number of embeddings (" +
                                            std::to_string(n) + ")");
    try {
        if (array.dtype() == DType::F16)
            return summarize(array.values<uint16_t>().data(), n, e, options);
        return summarize(array.values<float>().data(), n, e, options);
    } catch (const std::invalid_argument& err) {
        throw DataError(array.source(), err.what());
    }
}

void run(const Options& o) {
    const NpyArray a = readEmbeddings(o.a), b = readEmbeddings(o.b);
    if (a.shape()[1] != b.shape()[1])
        throw DataError(o.b, "embedding width " + std::to_string(b.shape()[1]) + " differs from " +
                                 o.a + " (" + std::to_string(a.shape()[1]) + ")");
    if (o.k < 1) throw UsageError("--k must be >= 1");
    KMeansOptions options;
    options.k = o.k;
    options.seed = o.seed;
    options.sampleCap = o.sampleCap;
    options.maxIterations = o.maxIterations;
    options.restarts = o.restarts;
    const ClusterSummary sa = summarizeFile(a, options), sb = summarizeFile(b, options);
    const double d = angularWasserstein(sa, sb);
    if (!o.json) {
        fmt::print("{:.6f}\n", d);
        return;
    }
    nlohmann::ordered_json j;
    j["D"] = d;
    j["K"] = o.k;
    j["n_a"] = a.shape()[0];
    j["n_b"] = b.shape()[0];
    j["E"] = a.shape()[1];
    j["seed"] = o.seed;
    fmt::print("{}\n", j.dump());
}

void setup(CLI::App& root) {
    auto* cmd = root.add_subcommand(
        "cluster-distance",
        "Angular Wasserstein distance between the spherical K-means clusterings of two "
        "embedding sets (float16/float32 [n, E] .npy)");
    auto o = std::make_shared<Options>();
    cmd->add_option("a", o->a, "First embeddings .npy")->required();
    cmd->add_option("b", o->b, "Second embeddings .npy")->required();
    addInt(*cmd, "--k", o->k, 1, 100000, "Clusters per set (default 10)");
    addSeed(*cmd, "--seed", o->seed, "Seed of k-means++ and the subsample (default 0)");
    addInt(*cmd, "--sample-cap", o->sampleCap, 0, kMaxCount,
           "Cluster at most this many points per set, then assign all; 0 = all "
           "(default 4096)");
    addInt(*cmd, "--max-iterations", o->maxIterations, 1, 1000000, "Lloyd iterations (default 50)");
    addInt(*cmd, "--restarts", o->restarts, 1, 10000,
           "Seedings per set; the lowest-objective run is kept (default 1)");
    cmd->add_flag("--json", o->json, "Print one JSON line: D, K, n_a, n_b, E, seed");
    cmd->callback([o] { run(*o); });
}

}  // namespace
PROREFF_VERB(cluster_distance, setup);
}  // namespace proreff::app
