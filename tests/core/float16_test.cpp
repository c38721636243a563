#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "core/io/float16.h"

using namespace proreff;

TEST(Float16, KnownValues) {
    EXPECT_EQ(floatToHalf(0.f), 0x0000);
    EXPECT_EQ(floatToHalf(-0.f), 0x8000);
    EXPECT_EQ(floatToHalf(1.f), 0x3c00);
    EXPECT_EQ(floatToHalf(-2.f), 0xc000);
    EXPECT_EQ(floatToHalf(65504.f), 0x7bff);
    EXPECT_EQ(floatToHalf(70000.f), 0x7c00);
    EXPECT_EQ(floatToHalf(std::numeric_limits<float>::infinity()), 0x7c00);
    EXPECT_TRUE(std::isnan(halfToFloat(floatToHalf(std::nanf("")))));
    EXPECT_EQ(floatToHalf(5.9604645e-8f), 0x0001);  // smallest subnormal
    EXPECT_EQ(halfToFloat(0x0001), 5.9604645e-8f);
    EXPECT_EQ(floatToHalf(1.f + 1.f / 2048.f), 0x3c00);  // tie rounds to even (down)
    EXPECT_EQ(floatToHalf(1.f + 3.f / 2048.f), 0x3c02);  // tie rounds to even (up)
}

TEST(Float16, EveryHalfRoundTrips) {
    for (uint32_t h = 0; h < 0x10000u; ++h) {
        const auto half = static_cast<uint16_t>(h);
        const float f = halfToFloat(half);
        if (std::isnan(f)) continue;
        ASSERT_EQ(floatToHalf(f), half) << "half 0x" << std::hex << h;
    }
}

TEST(Float16, RoundingErrorWithinHalfUlp) {
    for (float x = -3.f; x < 3.f; x += 0.000731f) {
        const float back = halfToFloat(floatToHalf(x));
        const float ulp = std::fabs(x) < 6.1e-5f ? 5.96e-8f : std::ldexp(1.f, std::ilogb(x) - 10);
        ASSERT_LE(std::fabs(back - x), 0.5f * ulp + 1e-12f) << x;
    }
}

TEST(Float16, BulkConversionsMatchScalar) {
    std::vector<float> in;
    for (int i = 0; i < 5003; ++i) in.push_back(std::ldexp(std::sin(0.37f * i), (i % 40) - 25));
    in.push_back(std::numeric_limits<float>::infinity());
    in.push_back(1.f + 1.f / 2048.f);
    std::vector<uint16_t> halves(in.size());
    floatsToHalves(in.data(), halves.data(), in.size());
    std::vector<float> back(in.size());
    halvesToFloats(halves.data(), back.data(), in.size());
    for (size_t i = 0; i < in.size(); ++i) {
        ASSERT_EQ(halves[i], floatToHalf(in[i])) << i << " " << in[i];
        ASSERT_EQ(back[i], halfToFloat(halves[i])) << i;
    }
}
