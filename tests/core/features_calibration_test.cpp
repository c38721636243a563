#include <gtest/gtest.h>

#include <cstdlib>
#include <iostream>

#include "core/errors.h"
#include "core/features/calibration.h"
#include "core/features/synth_encoder.h"
#include "features_scenes.h"

namespace proreff {
namespace {

struct Scenes {
    std::vector<test::KitchenScene> scenes;
    std::vector<CalibrationSample> samples;
};

// Keeps the instance tables alive next to the samples that point at them.
std::unique_ptr<Scenes> encodeScenes(const Encoder& enc, int variants) {
    auto out = std::make_unique<Scenes>();
    for (int v = 0; v < variants; ++v) out->scenes.push_back(test::kitchenScene(uint32_t(v)));
    for (int v = 0; v < variants; ++v) {
        CalibrationSample s;
        s.input.instance = out->scenes[size_t(v)].instance;
        s.input.instances = &out->scenes[size_t(v)].infos;
        s.input.viewSeed = 1000 + uint64_t(v);
        s.grid = enc.encode(s.input);
        out->samples.push_back(std::move(s));
    }
    return out;
}

TEST(Calibration, BucketsPatchesByWhatTheirCellShows) {
    const SynthEncoder enc(SynthEncoderConfig::dino(), test::kitchenPrior());
    const auto data = encodeScenes(enc, 2);
    const CalibrationReport rep = measureCalibration(enc, data->samples, "kettle");
    EXPECT_EQ(rep.encoder, "synth-dino");
    EXPECT_EQ(rep.targetRooms, std::vector<std::string>{"k"});
    ASSERT_EQ(rep.buckets.size(), size_t(kCalibrationRows));
    EXPECT_EQ(rep.bucket(CalibrationRow::TargetFilling).count, 2u * 100);
    EXPECT_EQ(rep.bucket(CalibrationRow::TargetPartly).count, 2u * 22);
    EXPECT_EQ(rep.bucket(CalibrationRow::TargetTrace).count, 0u);
    EXPECT_EQ(rep.bucket(CalibrationRow::LookAlikeFilling).count, 2u * 110);
    EXPECT_EQ(rep.bucket(CalibrationRow::LookAlikePartly).count, 0u);
    // Rows 30-36 (y >= 300) are the bathroom wall and the living-room floor: elsewhere.
    EXPECT_EQ(rep.bucket(CalibrationRow::Elsewhere).count, 2u * 7 * 37);
    size_t total = 0;
    for (const auto& b : rep.buckets) total += b.count;
    EXPECT_EQ(total, 2u * 37 * 37);
}

TEST(Calibration, SynthDinoMatchesTheTable) {
    const SynthEncoder enc(SynthEncoderConfig::dino(), test::kitchenPrior());
    const auto data = encodeScenes(enc, 6);
    const CalibrationReport rep = measureCalibration(enc, data->samples, "kettle");
    for (const auto& b : rep.buckets) {
        if (!b.hasBand) continue;
        EXPECT_GT(b.count, 0u) << b.label;
        EXPECT_TRUE(b.meanInBand()) << b.label << " mean " << b.mean << "\n" << rep.toMarkdown();
        EXPECT_TRUE(b.median >= b.bandLow && b.median <= b.bandHigh) << b.label;
    }
    // The success threshold separates close-ups from look-alikes almost always.
    EXPECT_GT(rep.bucket(CalibrationRow::TargetFilling).p5, 0.55f);
    EXPECT_LT(rep.bucket(CalibrationRow::LookAlikeFilling).p95, 0.55f);
    EXPECT_LT(rep.bucket(CalibrationRow::Elsewhere).p95, 0.15f);
}

TEST(Calibration, SynthClipIsCoarserAndNoisierWithTheSameOrdering) {
    const SynthEncoder dino(SynthEncoderConfig::dino(), test::kitchenPrior());
    const SynthEncoder clip(SynthEncoderConfig::clip(), test::kitchenPrior());
    const auto dd = encodeScenes(dino, 6), cd = encodeScenes(clip, 6);
    const CalibrationReport d = measureCalibration(dino, dd->samples, "kettle");
    const CalibrationReport c = measureCalibration(clip, cd->samples, "kettle");
    if (std::getenv("PROREFF_PRINT_CALIBRATION"))
        std::cout << d.toMarkdown() << "\n" << c.toMarkdown();
    using R = CalibrationRow;
    for (const auto* rep : {&d, &c}) {
        EXPECT_GT(rep->bucket(R::TargetFilling).mean, rep->bucket(R::TargetPartly).mean);
        EXPECT_GT(rep->bucket(R::TargetFilling).mean, rep->bucket(R::LookAlikeFilling).mean);
        EXPECT_GT(rep->bucket(R::LookAlikeFilling).mean, rep->bucket(R::SameRoom).mean);
        EXPECT_GT(rep->bucket(R::SameRoom).mean, rep->bucket(R::Elsewhere).mean);
    }
    EXPECT_LT(c.bucket(R::TargetFilling).count * 4, d.bucket(R::TargetFilling).count);
    const auto spread = [](const CalibrationBucket& b) { return b.p95 - b.p5; };
    EXPECT_GT(spread(c.bucket(R::TargetFilling)), spread(d.bucket(R::TargetFilling)));
    EXPECT_GT(spread(c.bucket(R::SameRoom)), spread(d.bucket(R::SameRoom)));
    const auto margin = [](const CalibrationReport& r) {
        return r.bucket(R::TargetFilling).mean - r.bucket(R::LookAlikeFilling).mean;
    };
    EXPECT_LT(margin(c), margin(d));
}

TEST(Calibration, ExplicitTargetRoomsAndMarkdown) {
    const SynthEncoder enc(SynthEncoderConfig::dino(), test::kitchenPrior());
    const auto data = encodeScenes(enc, 1);
    CalibrationOptions opts;
    opts.targetRooms = {"b"};  // now the bathroom wall is "same room", the kitchen wall is not
    const CalibrationReport rep = measureCalibration(enc, data->samples, "kettle", opts);
    EXPECT_EQ(rep.bucket(CalibrationRow::SameRoom).count, size_t(7 * 18));  // cols 0-17
    const std::string md = rep.toMarkdown();
    EXPECT_NE(md.find("| target filling the patch | > 0.55 | 100 |"), std::string::npos) << md;
    EXPECT_NE(md.find("unrelated, elsewhere"), std::string::npos);
}

TEST(Calibration, RejectsMismatchedSamples) {
    const SynthEncoder enc(SynthEncoderConfig::dino());
    const SynthEncoder clip(SynthEncoderConfig::clip());
    auto data = encodeScenes(clip, 1);
    EXPECT_THROW(measureCalibration(enc, data->samples, "kettle"), DataError);
    data = encodeScenes(enc, 1);
    data->samples[0].input.instance = cv::Mat();
    try {
        measureCalibration(enc, data->samples, "kettle");
        FAIL() << "no throw";
    } catch (const DataError& e) {
        EXPECT_EQ(e.path(), "calibration sample 0");
    }
}

}  // namespace
}  // namespace proreff
