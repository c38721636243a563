// Runs the built `proreff cluster-distance` and `proreff bench cluster`.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <vector>

#include "core/cluster/angular_wasserstein.h"
#include "core/io/npy.h"
#include "core/util/rng.h"
#include "tests/app/run_cli.h"

using namespace proreff;
using proreff::test::quoted;
using proreff::test::runCli;
using proreff::test::TempDir;
namespace fs = std::filesystem;

namespace {

/// n x dim rows around k random directions, normalised.
std::vector<float> clustered(size_t n, int dim, int k, uint64_t seed) {
    Rng rng(seed);
    std::vector<float> centres(static_cast<size_t>(k * dim));
    for (float& c : centres) c = static_cast<float>(rng.normal(0, 1));
    std::vector<float> rows(n * static_cast<size_t>(dim));
    for (size_t i = 0; i < n; ++i) {
        double norm2 = 0;
        for (int e = 0; e < dim; ++e) {
            float& x = rows[i * dim + e];
            x = centres[(i % k) * dim + e] + static_cast<float>(rng.normal(0, 0.3));
            norm2 += x * x;
        }
        for (int e = 0; e < dim; ++e) rows[i * dim + e] /= static_cast<float>(std::sqrt(norm2));
    }
    return rows;
}

}  // namespace

TEST(ClusterDistanceCli, MatchesTheLibraryForFloat32AndFloat16Files) {
    TempDir dir("cluster_distance");
    const std::vector<float> a = clustered(600, 24, 5, 1), b = clustered(400, 24, 5, 2);
    writeNpy(dir.path / "a.npy", {600, 24}, a);
    writeNpyAsF16(dir.path / "b.npy", {400, 24}, b);

    const auto r = runCli("cluster-distance " + quoted(dir.path / "a.npy") + " " +
                              quoted(dir.path / "b.npy") + " --k 5 --seed 3 --json",
                          dir.path);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["K"], 5);
    EXPECT_EQ(j["n_a"], 600);
    EXPECT_EQ(j["n_b"], 400);
    EXPECT_EQ(j["E"], 24);

    KMeansOptions o;
    o.k = 5;
    o.seed = 3;
    const NpyArray hb = readNpy(dir.path / "b.npy");
    const double expected = angularWasserstein(summarize(a.data(), 600, 24, o),
                                               summarize(hb.values<uint16_t>().data(), 400, 24, o));
    EXPECT_NEAR(j["D"].get<double>(), expected, 1e-12);
    EXPECT_GT(expected, 0.0);

    const auto plain = runCli("cluster-distance " + quoted(dir.path / "a.npy") + " " +
                                  quoted(dir.path / "a.npy") + " --k 5",
                              dir.path);
    ASSERT_EQ(plain.exitCode, 0) << plain.err;
    EXPECT_NEAR(std::stod(plain.out), 0.0, 1e-9);
}

TEST(ClusterDistanceCli, BadInputsNameTheFileAndExit1) {
    TempDir dir("cluster_distance_bad");
    writeNpy(dir.path / "a.npy", {50, 8}, clustered(50, 8, 3, 1));
    writeNpy(dir.path / "wide.npy", {50, 9}, clustered(50, 9, 3, 2));
    writeNpy(dir.path / "few.npy", {4, 8}, clustered(4, 8, 2, 3));
    writeNpy(dir.path / "empty.npy", {0, 8}, std::vector<float>{});
    writeNpy(dir.path / "ints.npy", {2, 8}, std::vector<int32_t>(16, 1));

    auto expectError = [&](const std::string& second, const std::string& phrase) {
        const auto r = runCli("cluster-distance " + quoted(dir.path / "a.npy") + " " +
                                  quoted(dir.path / second) + " --k 5",
                              dir.path);
        EXPECT_EQ(r.exitCode, 1) << second;
        EXPECT_NE(r.err.find(second), std::string::npos) << r.err;
        EXPECT_NE(r.err.find(phrase), std::string::npos) << r.err;
        EXPECT_TRUE(r.out.empty()) << r.out;
    };
    expectError("wide.npy", "width 9 differs");
    expectError("few.npy", "K = 5 is larger than the number of embeddings (4)");
    expectError("empty.npy", "no embeddings");
    expectError("ints.npy", "expected float16 or float32");
    expectError("missing.npy", "missing.npy");
}

TEST(BenchClusterCli, PrintsOneJsonLine) {
    TempDir dir("bench_cluster");
    const auto r = runCli("bench cluster --points 3000 --dim 64 --k 6 --repeats 1 --f16", dir.path);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["bench"], "cluster");
    EXPECT_EQ(j["points"], 3000);
    EXPECT_EQ(j["dtype"], "float16");
    for (const char* key : {"summarize_a_ms", "summarize_b_ms", "distance_ms", "total_ms"})
        EXPECT_GT(j[key].get<double>(), 0.0) << key;
    EXPECT_GT(j["D"].get<double>(), 0.0);
}
