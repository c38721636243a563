#include <gtest/gtest.h>

#include <stdexcept>

#include "core/features/calibration_pool.h"
#include "core/features/instance_infos.h"

namespace proreff {
namespace {

/// A report whose row i has count counts[i] and mean means[i] (quantiles mean -/+ 0.1).
CalibrationReport handMade(const std::string& target, const std::vector<size_t>& counts,
                           const std::vector<float>& means, const std::string& encoder = "enc") {
    CalibrationReport r;
    r.encoder = encoder;
    r.target = target;
    for (int i = 0; i < kCalibrationRows; ++i) {
        CalibrationBucket b;
        b.row = CalibrationRow(i);
        b.label = "row " + std::to_string(i);
        b.hasBand = i != int(CalibrationRow::TargetTrace);
        b.bandLow = 0.1f * float(i);
        b.bandHigh = 0.1f * float(i) + 0.2f;
        b.count = counts[size_t(i)];
        if (b.count > 0) {
            b.mean = means[size_t(i)];
            b.p5 = b.mean - 0.1f;
            b.median = b.mean;
            b.p95 = b.mean + 0.1f;
        }
        r.buckets.push_back(b);
    }
    return r;
}

TEST(CalibrationPool, CountWeightedMeansAndPerTargetRange) {
    const auto a =
        handMade("kettle", {100, 50, 0, 10, 0, 300, 1000}, {0.7f, 0.4f, 0, 0.3f, 0, 0.2f, 0.05f});
    const auto b =
        handMade("cup", {300, 0, 5, 30, 0, 100, 3000}, {0.6f, 0, 0.2f, 0.4f, 0, 0.1f, 0.01f});
    const PooledCalibration p = poolCalibration({a, b});
    EXPECT_EQ(p.encoder, "enc");
    EXPECT_EQ(p.targets, (std::vector<std::string>{"kettle", "cup"}));
    ASSERT_EQ(p.buckets.size(), size_t(kCalibrationRows));
    using R = CalibrationRow;
    const auto& fill = p.bucket(R::TargetFilling);
    EXPECT_EQ(fill.count, 400u);
    EXPECT_EQ(fill.targets, 2u);
    EXPECT_NEAR(fill.mean, (100 * 0.7 + 300 * 0.6) / 400, 1e-6);
    EXPECT_NEAR(fill.p5, fill.mean - 0.1f, 1e-6);
    EXPECT_NEAR(fill.p95, fill.mean + 0.1f, 1e-6);
    EXPECT_FLOAT_EQ(fill.meanMin, 0.6f);
    EXPECT_FLOAT_EQ(fill.meanMax, 0.7f);
    // A target without patches in a row neither counts nor moves the range.
    const auto& partly = p.bucket(R::TargetPartly);
    EXPECT_EQ(partly.count, 50u);
    EXPECT_EQ(partly.targets, 1u);
    EXPECT_FLOAT_EQ(partly.mean, 0.4f);
    EXPECT_FLOAT_EQ(partly.meanMin, 0.4f);
    EXPECT_FLOAT_EQ(partly.meanMax, 0.4f);
    const auto& none = p.bucket(R::LookAlikePartly);
    EXPECT_EQ(none.count, 0u);
    EXPECT_FALSE(none.meanInBand());
    EXPECT_NEAR(p.bucket(R::Elsewhere).mean, (1000 * 0.05 + 3000 * 0.01) / 4000.0, 1e-6);
    // Bands come from the reports: row 0 is 0 - 0.2, so a filling mean of 0.625 is out of band.
    EXPECT_FALSE(fill.meanInBand());
    const auto& look = p.bucket(R::LookAlikeFilling);  // band 0.3 - 0.5
    EXPECT_NEAR(look.mean, 0.375f, 1e-6);
    EXPECT_TRUE(look.meanInBand());
    const std::string md = p.toMarkdown();
    EXPECT_NE(md.find("| row 0 | 0.00 - 0.20 | 0.625 |"), std::string::npos) << md;
    EXPECT_NE(md.find("| 400 | 2 | 0.600 - 0.700 | NO |"), std::string::npos) << md;
    EXPECT_NE(md.find("| row 4 | 0.40 - 0.60 | - | - | - | - | 0 | 0 | - | no data |"),
              std::string::npos)
        << md;
}

TEST(CalibrationPool, RejectsEmptyMixedOrMalformedReports) {
    EXPECT_THROW(poolCalibration({}), std::invalid_argument);
    const std::vector<size_t> counts(kCalibrationRows, 1);
    const std::vector<float> means(kCalibrationRows, 0.1f);
    EXPECT_THROW(poolCalibration({handMade("a", counts, means, "x"), handMade("b", counts, means)}),
                 std::invalid_argument);
    auto shortReport = handMade("a", counts, means);
    shortReport.buckets.pop_back();
    EXPECT_THROW(poolCalibration({shortReport}), std::invalid_argument);
    auto swapped = handMade("a", counts, means);
    std::swap(swapped.buckets[0], swapped.buckets[1]);
    EXPECT_THROW(poolCalibration({swapped}), std::invalid_argument);
}

TEST(InstanceInfos, IdsAreObjectIndexPlusOneWithCategoryRoomAndSeed) {
    House h;
    h.regions.resize(2);
    h.regions[0].label = "k";
    h.regions[1].label = "b";
    h.categories.resize(2);
    h.categories[0].name = "kettle";
    h.categories[1].name = "teddy bear";
    h.objects.resize(3);
    h.objects[0].category = 1;
    h.objects[0].region = 1;
    h.objects[1].category = 0;
    h.objects[1].region = 0;
    h.objects[2].category = -1;
    h.objects[2].region = -1;
    const auto infos = instanceInfos(h, "scanA");
    ASSERT_EQ(infos.size(), 4u);
    EXPECT_EQ(infos[0].category, "");
    EXPECT_EQ(infos[1].category, "teddy bear");
    EXPECT_EQ(infos[1].room, "b");
    EXPECT_EQ(infos[2].category, "kettle");
    EXPECT_EQ(infos[2].room, "k");
    EXPECT_EQ(infos[3].category, "");
    EXPECT_EQ(infos[3].room, "");
    EXPECT_NE(infos[1].seed, infos[2].seed);
    const auto other = instanceInfos(h, "scanB");
    EXPECT_NE(other[1].seed, infos[1].seed);
    EXPECT_EQ(instanceInfos(h, "scanA")[2].seed, infos[2].seed);
    EXPECT_EQ(viewSeed("s", "p", 3), viewSeed("s", "p", 3));
    EXPECT_NE(viewSeed("s", "p", 3), viewSeed("s", "p", 4));
    EXPECT_NE(viewSeed("s", "p", 3), viewSeed("s", "q", 3));
}

}  // namespace
}  // namespace proreff
