// A point quantity owns its values, colour map, range (auto, percentile, manual, reversed),
// histogram and its GPU side: a draw re-sends only what changed since the quantity last drew.
#include "app/studio/point_quantity.h"

#include <gtest/gtest.h>

#include <numeric>

#include "core/errors.h"
#include "renderer/gl_context.h"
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
    PointQuantity q("similarity", RangeFit::Manual, {0.f, 1.f});
    q.setScalars(std::vector<float>(100, 0.5f));
    EXPECT_EQ(q.gpu(), nullptr);  // nothing on the GPU before the first draw
    const Eigen::Matrix4f I = Eigen::Matrix4f::Identity();
    auto draw = [&](uint64_t positionsKey, const std::vector<uint8_t>& mask, uint64_t maskKey) {
        bindDefaultFramebuffer(64, 64);
        q.draw(positions, positionsKey, mask, maskKey, 2.f, I, I);
    };
    draw(1, {}, 1);
    ASSERT_NE(q.gpu(), nullptr);
    const PointRenderer::UploadCounts first = q.gpu()->uploads();
    EXPECT_EQ(first.positions, 1);
    EXPECT_EQ(first.scalars, 1);
    draw(1, {}, 1);  // nothing changed: nothing re-sent
    EXPECT_EQ(q.gpu()->uploads().positions, 1);
    EXPECT_EQ(q.gpu()->uploads().scalars, 1);
    EXPECT_EQ(q.gpu()->uploads().colormap, first.colormap);
    EXPECT_EQ(q.gpu()->uploads().visibility, first.visibility);
    q.setScalars(std::vector<float>(100, 0.7f));  // new values: the scalars alone
    draw(1, {}, 1);
    EXPECT_EQ(q.gpu()->uploads().scalars, 2);
    EXPECT_EQ(q.gpu()->uploads().positions, 1);
    q.setColormap("magma");  // a new map: its table once
    draw(1, {}, 1);
    draw(1, {}, 1);
    EXPECT_EQ(q.gpu()->uploads().colormap, first.colormap + 1);
    EXPECT_EQ(q.gpu()->coloring(), PointColoring::Scalar);
    std::vector<uint8_t> half(100, 0);
    std::fill(half.begin(), half.begin() + 50, 1);
    draw(1, half, 2);  // a new mask: the mask alone
    draw(1, half, 2);
    EXPECT_EQ(q.gpu()->uploads().visibility, first.visibility + 1);
    EXPECT_EQ(q.gpu()->uploads().scalars, 2);
    draw(2, half, 2);  // new positions (another cloud): everything again
    EXPECT_EQ(q.gpu()->uploads().positions, 2);
    EXPECT_EQ(q.gpu()->uploads().scalars, 3);
    // The reversed range goes to the GPU high to low.
    q.setReversed(true);
    draw(2, half, 2);
    EXPECT_FLOAT_EQ(q.gpu()->rangeMin(), 1.f);
    EXPECT_FLOAT_EQ(q.gpu()->rangeMax(), 0.f);
    // Without values the points are drawn in one grey.
    q.clear();
    draw(2, half, 2);
    EXPECT_EQ(q.gpu()->coloring(), PointColoring::Uniform);
}

}  // namespace
