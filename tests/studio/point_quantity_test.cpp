// A point quantity owns its values, colour map, range (auto, percentile, manual, reversed),
// histogram and the GPU side of its values over the cloud's shared positions: a draw re-sends
// only what changed since the quantity last drew.
#include "app/studio/point_quantity.h"

#include <gtest/gtest.h>

#include <numeric>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "core/errors.h"
#include "renderer/gl_context.h"
#include "renderer/point_positions.h"
#include "renderer/point_renderer.h"
#include "renderer/render_target.h"

using namespace proreff;
using namespace proreff::app;

namespace {

std::vector<float> ramp(size_t n) {
    std::vector<float> v(n);
    std::iota(v.begin(), v.end(), 0.f);
    return v;
}

TEST(PointQuantity, FitsItsRangeToTheShownValues) {
    PointQuantity q("height");
    EXPECT_FALSE(q.hasValues());
    q.setScalars(ramp(101));  // 0..100
    q.prepare({}, 1);
    EXPECT_FLOAT_EQ(q.range().lo, 0.f);
    EXPECT_FLOAT_EQ(q.range().hi, 100.f);
    // A mask hiding the upper half refits (the key tells the masks apart).
    std::vector<uint8_t> lower(101, 0);
    std::fill(lower.begin(), lower.begin() + 51, 1);
    q.prepare(lower, 2);
    EXPECT_FLOAT_EQ(q.range().hi, 50.f);
    ASSERT_EQ(q.histogram().size(), size_t(PointQuantity::kHistogramBins));
    EXPECT_EQ(std::accumulate(q.histogram().begin(), q.histogram().end(), 0u), 51u);
    // Percentiles, then a manual range that new values keep.
    q.setPercentiles(10.f, 90.f);
    q.setFit(RangeFit::Percentile);
    q.prepare({}, 3);
    EXPECT_NEAR(q.range().lo, 10.f, 1.f);
    EXPECT_NEAR(q.range().hi, 90.f, 1.f);
    q.setManualRange(-1.f, 2.f);
    q.setScalars(ramp(7));
    q.prepare({}, 3);
    EXPECT_EQ(q.fit(), RangeFit::Manual);
    EXPECT_FLOAT_EQ(q.range().lo, -1.f);
    EXPECT_FLOAT_EQ(q.range().hi, 2.f);
    EXPECT_THROW(q.setManualRange(2.f, 1.f), UsageError);
    EXPECT_THROW(q.setPercentiles(50.f, 50.f), UsageError);
    EXPECT_THROW(q.setColormap("rainbow"), UsageError);
    EXPECT_EQ(q.colormap(), "viridis");
}

TEST(PointQuantity, ColoursHaveNoHistogram) {
    PointQuantity q("rgb");
    q.setColors(std::vector<Eigen::Vector3f>(5, Eigen::Vector3f(1, 0, 0)));
    q.prepare({}, 1);
    EXPECT_TRUE(q.isColor());
    EXPECT_TRUE(q.histogram().empty());
}

TEST(PointQuantity, ADrawResendsOnlyWhatChanged) {
    auto ctx = createContext("osmesa", 64, 64);
    ctx->makeCurrent();
    std::vector<Eigen::Vector3f> positions(100);
    for (size_t i = 0; i < positions.size(); ++i) positions[i] = {float(i) * 0.01f, 0.f, 0.f};
    PointPositions cloud;
    cloud.set(positions);
    PointQuantity q("similarity", RangeFit::Manual, {0.f, 1.f});
    q.setScalars(std::vector<float>(100, 0.5f));
    EXPECT_EQ(q.gpu(), nullptr);  // nothing on the GPU before the first draw
    const Eigen::Matrix4f I = Eigen::Matrix4f::Identity();
    auto draw = [&](const std::vector<uint8_t>& mask, uint64_t maskKey) {
        bindDefaultFramebuffer(64, 64);
        q.draw(cloud, mask, maskKey, 2.f, I, I);
    };
    draw({}, 1);
    ASSERT_NE(q.gpu(), nullptr);
    const PointRenderer::UploadCounts first = q.gpu()->uploads();
    EXPECT_EQ(first.positions, 0);  // the cloud's, shared
    EXPECT_EQ(first.scalars, 1);
    draw({}, 1);  // nothing changed: nothing re-sent
    EXPECT_EQ(q.gpu()->uploads().scalars, 1);
    EXPECT_EQ(q.gpu()->uploads().colormap, first.colormap);
    EXPECT_EQ(q.gpu()->uploads().visibility, first.visibility);
    q.setScalars(std::vector<float>(100, 0.7f));  // new values: the scalars alone
    draw({}, 1);
    EXPECT_EQ(q.gpu()->uploads().scalars, 2);
    q.setColormap("magma");  // a new map: its table once
    draw({}, 1);
    draw({}, 1);
    EXPECT_EQ(q.gpu()->uploads().colormap, first.colormap + 1);
    EXPECT_EQ(q.gpu()->coloring(), PointColoring::Scalar);
    std::vector<uint8_t> half(100, 0);
    std::fill(half.begin(), half.begin() + 50, 1);
    draw(half, 2);  // a new mask: the mask alone
    draw(half, 2);
    EXPECT_EQ(q.gpu()->uploads().visibility, first.visibility + 1);
    EXPECT_EQ(q.gpu()->uploads().scalars, 2);
    cloud.set(positions);  // new positions (another cloud): the values again
    draw(half, 2);
    EXPECT_EQ(q.gpu()->uploads().scalars, 3);
    EXPECT_EQ(q.gpu()->uploads().positions, 0);
    EXPECT_EQ(cloud.uploads(), 2);
    // The reversed range goes to the GPU high to low.
    q.setReversed(true);
    draw(half, 2);
    EXPECT_FLOAT_EQ(q.gpu()->rangeMin(), 1.f);
    EXPECT_FLOAT_EQ(q.gpu()->rangeMax(), 0.f);
    // Without values the points are drawn in one grey.
    q.clear();
    draw(half, 2);
    EXPECT_EQ(q.gpu()->coloring(), PointColoring::Uniform);
}

// Two quantities over one cloud: its positions went to the GPU once, each quantity's values
// apart, and each draws its own colours over them (the same pixels as a renderer of its own).
TEST(PointQuantity, QuantitiesShareTheCloudsPositions) {
    auto ctx = createContext("osmesa", 64, 64);
    ctx->makeCurrent();
    std::vector<Eigen::Vector3f> positions;
    for (int y = 0; y < 10; ++y)
        for (int x = 0; x < 10; ++x) positions.push_back({-0.9f + 0.2f * x, -0.9f + 0.2f * y, 0.f});
    PointPositions cloud;
    cloud.set(positions);
    PointQuantity low("low", RangeFit::Manual, {0.f, 1.f}),
        high("high", RangeFit::Manual, {0.f, 1.f});
    low.setScalars(std::vector<float>(100, 0.f));
    high.setScalars(std::vector<float>(100, 1.f));
    const Eigen::Matrix4f I = Eigen::Matrix4f::Identity();
    auto drawn = [&](PointQuantity& q) {
        bindDefaultFramebuffer(64, 64);
        clearBound({0.f, 0.f, 0.f});
        q.draw(cloud, {}, 1, 4.f, I, I);
        return readDefaultFramebufferRgb(64, 64);
    };
    const cv::Mat a = drawn(low), b = drawn(high), a2 = drawn(low);
    EXPECT_EQ(cloud.uploads(), 1);
    EXPECT_EQ(low.gpu()->uploads().positions, 0);
    EXPECT_EQ(high.gpu()->uploads().positions, 0);
    EXPECT_EQ(low.gpu()->pointCount(), 100u);
    // viridis: 0 is dark purple, 1 yellow; the same points, each in its own colour.
    EXPECT_GT(cv::countNonZero(a.reshape(1)), 0);
    EXPECT_GT(cv::norm(a, b, cv::NORM_L1), 0.0);
    EXPECT_EQ(cv::norm(a, a2, cv::NORM_L1), 0.0);
    cv::Mat maskA, maskB;
    cv::cvtColor(a, maskA, cv::COLOR_RGB2GRAY);
    cv::cvtColor(b, maskB, cv::COLOR_RGB2GRAY);
    EXPECT_EQ(cv::countNonZero(maskA), cv::countNonZero(maskB));
}

}  // namespace
