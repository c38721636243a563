// core/field/bf16_gemm.h against a double-precision product of the bfloat16-rounded operands:
// every block shape (1-4 row blocks, 1-4 columns, ragged edges, an odd k), row- and column-major
// and transposed operands, overwrite and accumulate. Skipped, saying why, on a CPU without
// AVX512-BF16; the rounding itself is tested everywhere.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "core/field/bf16_gemm.h"

using namespace proreff;

TEST(Bf16Gemm, RoundsToTheNearestBfloat16TiesToEven) {
    EXPECT_EQ(roundToBf16(1.0f), 1.0f);
    EXPECT_EQ(roundToBf16(1.0f + 1.0f / 256), 1.0f);  // a tie: to the even mantissa
    EXPECT_EQ(roundToBf16(1.0f + 3.0f / 256), 1.0f + 4.0f / 256);
    EXPECT_EQ(roundToBf16(-2.5f), -2.5f);
    EXPECT_TRUE(std::isnan(roundToBf16(std::numeric_limits<float>::quiet_NaN())));
    EXPECT_NEAR(roundToBf16(0.1f), 0.1f, 0.1f / 256);
    EXPECT_EQ(bf16AutoPrecision(), bf16GemmAvailable() ? "bf16" : "fp32");
}

TEST(Bf16Gemm, MatchesTheProductOfTheRoundedOperands) {
    if (!bf16GemmAvailable())
        GTEST_SKIP() << "this CPU reports no AVX512-BF16 (cpuid 7.1 EAX bit 5), or its OS does "
                        "not save the AVX-512 state: the FP32 path runs here instead";
    std::mt19937 rng(1);
    std::normal_distribution<float> g(0.f, 1.f);
    for (int m : {16, 32, 48, 64, 80, 256})
        for (int n : {1, 2, 3, 4, 5, 7, 19, 64})
            for (int k : {1, 2, 7, 33, 256}) {
                for (int layout = 0; layout < 3; ++layout) {
                    std::vector<float> av(size_t(m) * k), bv(size_t(k) * n);
                    for (float& x : av) x = g(rng);
                    for (float& x : bv) x = g(rng);
                    // 0: A row-major, B column-major; 1: A column-major (a transpose's view),
                    // B row-major; 2: both column-major.
                    StridedMatrix a{av.data(), layout == 0 ? k : 1, layout == 0 ? 1 : m};
                    StridedMatrix b{bv.data(), layout == 1 ? n : 1, layout == 1 ? 1 : k};
                    const int ldc = m + 3;
                    std::vector<float> c(size_t(ldc) * n, 0.5f);
                    const bool accumulate = (m + n + k + layout) % 2 == 0;
                    gemmBf16(m, n, k, a, b, c.data(), ldc, accumulate);
                    for (int j = 0; j < n; ++j)
                        for (int i = 0; i < m; ++i) {
                            double ref = accumulate ? 0.5 : 0.0, scale = 1e-30;
                            for (int kk = 0; kk < k; ++kk) {
                                const double p =
                                    double(roundToBf16(a(i, kk))) * double(roundToBf16(b(kk, j)));
                                ref += p;
                                scale += std::abs(p);
                            }
                            ASSERT_NEAR(c[size_t(i) + size_t(j) * ldc], ref, 1e-5 * scale + 1e-6)
                                << "m " << m << " n " << n << " k " << k << " layout " << layout
                                << " at (" << i << ", " << j << ")";
                        }
                    // The padding between columns is never written.
                    for (int j = 0; j < n; ++j)
                        for (int i = m; i < ldc; ++i)
                            ASSERT_EQ(c[size_t(i) + size_t(j) * ldc], 0.5f);
                }
            }
    std::vector<float> x(16 * 4, 1.f), y(16 * 4);
    EXPECT_THROW(gemmBf16(8, 1, 1, {x.data(), 1, 8}, {x.data(), 1, 1}, y.data(), 8, false),
                 std::invalid_argument);
}
