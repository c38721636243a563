#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>

#include "core/errors.h"
#include "core/features/synth_encoder.h"
#include "features_scenes.h"

namespace proreff {
namespace {

Eigen::Map<const Eigen::VectorXf> patchVec(const PatchGrid& g, int r, int c) {
    return Eigen::Map<const Eigen::VectorXf>(g.patch(r, c), g.dim);
}

using test::inputOf;

TEST(SynthEncoder, DefaultConfigurations) {
    const SynthEncoder dino(SynthEncoderConfig::dino()), clip(SynthEncoderConfig::clip());
    EXPECT_EQ(dino.name(), "synth-dino");
    EXPECT_EQ(dino.dim(), 768);
    EXPECT_EQ(dino.gridRows(), 37);
    EXPECT_EQ(dino.gridCols(), 37);
    EXPECT_EQ(clip.name(), "synth-clip");
    EXPECT_EQ(clip.dim(), 512);
    EXPECT_LT(clip.gridRows(), dino.gridRows());
    EXPECT_GT(clip.config().noiseWeight, dino.config().noiseWeight);
    // A bigger language gap: CLIP's texts share more of the gap direction.
    EXPECT_GT(clip.encodeText("kettle").dot(clip.encodeText("sofa")),
              dino.encodeText("kettle").dot(dino.encodeText("sofa")) + 0.05f);
}

TEST(SynthEncoder, PatchesAndTextsAreUnitVectors) {
    const auto scene = test::kitchenScene(0);
    for (const auto& config : {SynthEncoderConfig::dino(), SynthEncoderConfig::clip()}) {
        const SynthEncoder enc(config, test::kitchenPrior());
        const PatchGrid g = enc.encode(inputOf(scene, 3));
        ASSERT_EQ(g.rows, config.rows);
        ASSERT_EQ(g.cols, config.cols);
        ASSERT_EQ(g.dim, config.dim);
        ASSERT_EQ(g.data.size(), size_t(g.rows) * g.cols * g.dim);
        for (int r = 0; r < g.rows; ++r)
            for (int c = 0; c < g.cols; ++c) EXPECT_NEAR(patchVec(g, r, c).norm(), 1.f, 1e-4f);
        for (const char* text : {"kettle", "pot", "a thing nobody named"})
            EXPECT_NEAR(enc.encodeText(text).norm(), 1.f, 1e-5f);
    }
}

TEST(SynthEncoder, SameViewSeedIsIdenticalOtherSeedChangesOnlyNoise) {
    const auto scene = test::kitchenScene(0);
    const SynthEncoder enc(SynthEncoderConfig::dino());
    const PatchGrid a = enc.encode(inputOf(scene, 42));
    const PatchGrid b = enc.encode(inputOf(scene, 42));
    const PatchGrid c = enc.encode(inputOf(scene, 43));
    EXPECT_EQ(a.data, b.data);
    EXPECT_NE(a.data, c.data);
    double minCos = 1, maxCos = -1;
    for (int r = 0; r < a.rows; ++r)
        for (int col = 0; col < a.cols; ++col) {
            const double cs = patchVec(a, r, col).dot(patchVec(c, r, col));
            minCos = std::min(minCos, cs);
            maxCos = std::max(maxCos, cs);
        }
    EXPECT_LT(maxCos, 0.9999);  // every patch got new noise
    EXPECT_GT(minCos, 0.8);     // but shows the same thing
}

TEST(SynthEncoder, InstancesOfOneCategoryDifferButStaySimilar) {
    auto scene = test::kitchenScene(0);
    const SynthEncoder enc(SynthEncoderConfig::dino());
    const PatchGrid g1 = enc.encode(inputOf(scene, 1));
    scene.infos[1].seed += 7777;  // another kitchen wall
    const PatchGrid g2 = enc.encode(inputOf(scene, 1));
    const PatchGrid g3 = enc.encode(inputOf(scene, 2));
    // (1, 30) is a wall-only patch. Both comparisons are across views (independent noise).
    const float otherInstance = patchVec(g1, 1, 30).dot(patchVec(g3, 1, 30));
    const float sameInstance = patchVec(g2, 1, 30).dot(patchVec(g3, 1, 30));
    EXPECT_LT(otherInstance, sameInstance - 0.05f);
    EXPECT_GT(otherInstance, 0.6f);
    // Walls of different rooms differ more than walls of one room.
    const float otherRoom = patchVec(g1, 1, 30).dot(patchVec(g3, 35, 5));
    EXPECT_LT(otherRoom, otherInstance - 0.1f);
}

TEST(SynthEncoder, SimilarityGrowsWithTheTargetsAreaInThePatch) {
    // One row of 5 patches, 20 x 20 pixels each; patch k shows the kettle on k/4 of its width.
    SynthEncoderConfig config = SynthEncoderConfig::dino();
    config.rows = 1;
    config.cols = 5;
    const SynthEncoder enc(config, test::kitchenPrior());
    cv::Mat img(20, 100, CV_16UC1, cv::Scalar(1));
    for (int k = 1; k <= 4; ++k) img(cv::Rect(20 * k, 0, 5 * k, 20)).setTo(2);
    const std::vector<InstanceInfo> infos = {{}, {"wall", "k", 1}, {"kettle", "k", 2}};
    const Eigen::VectorXf text = enc.encodeText("kettle");
    std::vector<double> mean(5, 0.0);
    for (uint64_t seed = 0; seed < 32; ++seed) {
        EncoderInput in;
        in.instance = img;
        in.instances = &infos;
        in.viewSeed = seed;
        const PatchGrid g = enc.encode(in);
        for (int k = 0; k < 5; ++k) mean[size_t(k)] += patchVec(g, 0, k).dot(text) / 32.0;
    }
    // Steep at small areas, flatter near a full patch (the mixture keeps its strength).
    for (int k = 1; k < 5; ++k) EXPECT_GT(mean[size_t(k)], mean[size_t(k - 1)] + 0.01) << k;
    EXPECT_GT(mean[2], mean[0] + 0.2);
    EXPECT_GT(mean[4], 0.55);
    EXPECT_LT(mean[0], 0.25);
}

TEST(SynthEncoder, TextSideHasALanguageGap) {
    const auto scene = test::kitchenScene(0);
    const SynthEncoder enc(SynthEncoderConfig::dino(), test::kitchenPrior());
    const PatchGrid g = enc.encode(inputOf(scene, 5));
    // Two kettle patches agree more with each other than either does with the text.
    const float imageImage = patchVec(g, 5, 5).dot(patchVec(g, 8, 9));
    const float textImage = patchVec(g, 5, 5).dot(enc.encodeText("kettle"));
    EXPECT_GT(imageImage, textImage + 0.1f);
    // Texts share the gap direction: unrelated names are still positively correlated.
    EXPECT_GT(enc.encodeText("kettle").dot(enc.encodeText("sofa")), 0.2f);
}

TEST(SynthEncoder, TextNamesAreNormalisedAndAnyTextWorks) {
    const SynthEncoder enc(SynthEncoderConfig::dino());
    EXPECT_TRUE(enc.encodeText("Coffee_Table ").isApprox(enc.encodeText("coffee table")));
    const Eigen::VectorXf a = enc.encodeText("zorblax"), b = enc.encodeText("quuxinator");
    EXPECT_TRUE(a.allFinite());
    EXPECT_LT(a.dot(b), 0.6f);
    EXPECT_TRUE(a.isApprox(enc.encodeText("zorblax")));
}

TEST(SynthEncoder, RoomPriorRaisesSameRoomContext) {
    const auto scene = test::kitchenScene(0);
    const SynthEncoder with(SynthEncoderConfig::dino(), test::kitchenPrior());
    const SynthEncoder without(SynthEncoderConfig::dino());
    const PatchGrid g = with.encode(inputOf(scene, 1));  // same model, so same patches
    const float wallWith = patchVec(g, 1, 30).dot(with.encodeText("kettle"));
    const float wallWithout = patchVec(g, 1, 30).dot(without.encodeText("kettle"));
    EXPECT_GT(wallWith, wallWithout + 0.1f);
    // Without a prior the concept takes the room's share, so a close-up still passes 0.55.
    EXPECT_GT(patchVec(g, 5, 5).dot(without.encodeText("kettle")), 0.5f);
}

TEST(SynthEncoder, BadInputsThrowDataError) {
    const SynthEncoder enc(SynthEncoderConfig::dino());
    const auto scene = test::kitchenScene(0);
    EncoderInput in = inputOf(scene, 0);
    in.instance = cv::Mat();
    EXPECT_THROW(enc.encode(in), DataError);
    in.instance = cv::Mat(370, 370, CV_8UC1, cv::Scalar(1));
    EXPECT_THROW(enc.encode(in), DataError);
    in.instance = cv::Mat(20, 20, CV_16UC1, cv::Scalar(1));  // smaller than 37 x 37
    EXPECT_THROW(enc.encode(in), DataError);
    in = inputOf(scene, 0);
    in.instances = nullptr;
    EXPECT_THROW(enc.encode(in), DataError);
    std::vector<InstanceInfo> tooFew(scene.infos.begin(), scene.infos.begin() + 3);
    in.instances = &tooFew;
    try {
        enc.encode(in);
        FAIL() << "no throw";
    } catch (const DataError& e) {
        EXPECT_NE(std::string(e.what()).find("instance id"), std::string::npos);
    }
    SynthEncoderConfig bad = SynthEncoderConfig::dino();
    bad.rows = 0;
    EXPECT_THROW(SynthEncoder{bad}, std::invalid_argument);
    bad = SynthEncoderConfig::dino();
    bad.familyShare = 1.5f;
    EXPECT_THROW(SynthEncoder{bad}, std::invalid_argument);
    bad = SynthEncoderConfig::dino();
    bad.noiseWeight = -0.1f;
    EXPECT_THROW(SynthEncoder{bad}, std::invalid_argument);
}

TEST(SynthEncoder, VoidPixelsNeedNoInfo) {
    const SynthEncoder enc(SynthEncoderConfig::clip());
    const std::vector<InstanceInfo> none;
    EncoderInput in;
    in.instance = cv::Mat(64, 64, CV_16UC1, cv::Scalar(0));
    in.instances = &none;
    const PatchGrid g = enc.encode(in);
    EXPECT_NEAR(patchVec(g, 0, 0).norm(), 1.f, 1e-4f);
    EXPECT_LT(patchVec(g, 0, 0).dot(enc.encodeText("kettle")), 0.15f);
}

}  // namespace
}  // namespace proreff
