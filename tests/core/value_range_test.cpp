// The colour range fits (auto, percentile, manual) and the histogram behind the studio's
// quantity panels.
#include "core/viz/value_range.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "core/errors.h"

using namespace proreff;

TEST(ValueRange, AutoSpansTheFiniteMaskedValues) {
    const std::vector<float> v{3.f, -1.f, NAN, 7.f, INFINITY, 2.f};
    auto r = fitValueRange(v, {}, RangeFit::Auto);
    ASSERT_TRUE(r);
    EXPECT_FLOAT_EQ(r->lo, -1.f);
    EXPECT_FLOAT_EQ(r->hi, 7.f);
    r = fitValueRange(v, {1, 0, 1, 0, 1, 1}, RangeFit::Auto);  // -1 and 7 hidden
    ASSERT_TRUE(r);
    EXPECT_FLOAT_EQ(r->lo, 2.f);
    EXPECT_FLOAT_EQ(r->hi, 3.f);
    EXPECT_FALSE(fitValueRange({NAN, NAN}, {}, RangeFit::Auto));
    EXPECT_FALSE(fitValueRange(v, {}, RangeFit::Manual));
    const auto one = fitValueRange({5.f, 5.f}, {}, RangeFit::Auto);
    ASSERT_TRUE(one);
    EXPECT_GT(one->hi, one->lo);
}

TEST(ValueRange, PercentilesIgnoreAFewOutliers) {
    std::vector<float> v(1000);
    std::iota(v.begin(), v.end(), 0.f);  // 0..999
    v[0] = -1e6f;
    v[999] = 1e6f;
    const auto r = fitValueRange(v, {}, RangeFit::Percentile, 2.f, 98.f);
    ASSERT_TRUE(r);
    EXPECT_NEAR(r->lo, 20.f, 1.f);
    EXPECT_NEAR(r->hi, 979.f, 1.f);
    const auto all = fitValueRange(v, {}, RangeFit::Percentile, 0.f, 100.f);
    EXPECT_FLOAT_EQ(all->lo, -1e6f);
    EXPECT_FLOAT_EQ(all->hi, 1e6f);
    EXPECT_THROW(fitValueRange(v, {}, RangeFit::Percentile, 60.f, 40.f), UsageError);
    EXPECT_THROW(fitValueRange(v, {1, 0}, RangeFit::Auto), UsageError);
}

TEST(ValueRange, HistogramCountsEveryShownValueOnce) {
    const std::vector<float> v{0.f, 0.1f, 0.5f, 0.99f, 1.f, 2.f, -3.f, NAN};
    const auto h = valueHistogram(v, {}, 0.f, 1.f, 4);
    ASSERT_EQ(h.size(), 4u);
    EXPECT_EQ(h[0], 3u);                                     // 0, 0.1 and -3 (clamped)
    EXPECT_EQ(h[2], 1u);                                     // 0.5
    EXPECT_EQ(h[3], 3u);                                     // 0.99, 1 and 2 (clamped)
    EXPECT_EQ(std::accumulate(h.begin(), h.end(), 0u), 7u);  // NaN left out
    // A reversed range bins the same values the same way.
    EXPECT_EQ(valueHistogram(v, {}, 1.f, 0.f, 4), h);
    const auto masked = valueHistogram(v, {1, 1, 1, 1, 1, 0, 0, 1}, 0.f, 1.f, 4);
    EXPECT_EQ(std::accumulate(masked.begin(), masked.end(), 0u), 5u);
    EXPECT_THROW(valueHistogram(v, {}, 1.f, 1.f, 4), UsageError);
    EXPECT_THROW(valueHistogram(v, {}, 0.f, 1.f, 0), UsageError);
}

TEST(ValueRange, FitNamesRoundTrip) {
    for (RangeFit f : {RangeFit::Auto, RangeFit::Percentile, RangeFit::Manual})
        EXPECT_EQ(parseRangeFit(rangeFitName(f)), f);
    EXPECT_FALSE(parseRangeFit("wide"));
}
