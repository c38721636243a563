// core/util/cpu_features.h: the kernels' build is one this machine runs, and the AVX2 and AVX-512
// builds of the field and clustering kernels give the same results up to float rounding (each
// compared where this machine runs both; skipped, saying why, where it does not).
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include "core/cluster/cluster_kernel.h"
#include "core/field/field_trainer.h"
#include "core/util/cpu_features.h"

using namespace proreff;

namespace {

/// Runs fn under each kernel build this machine runs and puts the chosen build back.
template <class Fn>
auto underEach(Fn fn) {
    const KernelIsa saved = kernelIsa();
    std::vector<decltype(fn())> out;
    for (KernelIsa isa : {KernelIsa::Avx2, KernelIsa::Avx512}) {
        setKernelIsa(isa);
        out.push_back(fn());
    }
    setKernelIsa(saved);
    return out;
}

bool bothRun() {
    return kernelIsaRuns(KernelIsa::Avx2) && kernelIsaRuns(KernelIsa::Avx512);
}

}  // namespace

TEST(CpuFeatures, TheKernelsUseABuildThisMachineRuns) {
    EXPECT_TRUE(cpuHasAvx2Fma()) << "the kernels need AVX2 and FMA";
    EXPECT_TRUE(kernelIsaRuns(kernelIsa()));
    EXPECT_EQ(cpuHasAvx512Bf16() && !cpuHasAvx512(), false);
    EXPECT_STREQ(kernelIsaName(KernelIsa::Avx2), "avx2");
    EXPECT_STREQ(kernelIsaName(KernelIsa::Avx512), "avx512");
    if (!kernelIsaRuns(KernelIsa::Avx512)) {
        EXPECT_THROW(setKernelIsa(KernelIsa::Avx512), std::runtime_error);
        EXPECT_EQ(kernelIsa(), KernelIsa::Avx2);
    } else if (std::getenv("PROREFF_KERNEL_ISA") == nullptr) {
        EXPECT_EQ(kernelIsa(), KernelIsa::Avx512) << "the widest build by default";
    }
}

TEST(CpuFeatures, BothFieldKernelBuildsTrainAlike) {
    if (!bothRun()) GTEST_SKIP() << "this CPU runs only the AVX2 build: nothing to compare with";
    const int E = 64;
    std::mt19937 rng(3);
    const TripletBatch b = randomTripletBatch(E, 2, 12, rng);
    const auto results = underEach([&] {
        FieldModel f(E, 4);
        AlignModel g(E, 5);
        FieldTrainer t(f, &g);
        const float loss = t.computeGradients(b);
        return std::pair(loss, t.fieldGradient());
    });
    EXPECT_NEAR(results[0].first, results[1].first, 1e-5 * (1 + std::abs(results[0].first)));
    double diff = 0, norm = 0;
    for (size_t i = 0; i < results[0].second.size(); ++i) {
        const double x = results[0].second[i], y = results[1].second[i];
        diff += (x - y) * (x - y);
        norm += x * x;
    }
    EXPECT_LT(std::sqrt(diff / norm), 1e-4);
}

TEST(CpuFeatures, BothClusteringBuildsAssignAlike) {
    if (!bothRun()) GTEST_SKIP() << "this CPU runs only the AVX2 build: nothing to compare with";
    const int dim = 96, k = 7;
    const size_t n = 500;
    std::mt19937 rng(6);
    std::normal_distribution<float> g(0.f, 1.f);
    std::vector<float> centroids(size_t(k) * dim), rows(n * dim);
    for (float& x : centroids) x = g(rng);
    for (float& x : rows) x = g(rng);
    cluster_kernel::normalizeRows(centroids.data(), size_t(k), dim);
    struct Out {
        std::vector<int> best;
        std::vector<float> cosine, sums;
    };
    const auto results = underEach([&] {
        Out o{std::vector<int>(n), std::vector<float>(n), std::vector<float>(size_t(k) * dim)};
        cluster_kernel::assignRows(rows.data(), n, dim, centroids.data(), k, o.best.data(),
                                   o.cosine.data(), nullptr, o.sums.data());
        return o;
    });
    int differ = 0;
    for (size_t i = 0; i < n; ++i) {
        differ += results[0].best[i] != results[1].best[i];
        EXPECT_NEAR(results[0].cosine[i], results[1].cosine[i], 1e-5f);
    }
    EXPECT_LE(differ, 1) << "only a near-tie may go either way";
    for (size_t i = 0; i < results[0].sums.size() && differ == 0; ++i)
        EXPECT_NEAR(results[0].sums[i], results[1].sums[i], 1e-4f);
}
