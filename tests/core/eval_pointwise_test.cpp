// Protocol (a): exactly the training triplets (N^2 per viewpoint, no augmentation), per
// configuration cos(mu, q_j); seeded.
#include <gtest/gtest.h>

#include "tests/common/scratch_dir.h"

#include "core/errors.h"
#include "core/eval/pointwise_eval.h"
#include "core/field/triplet_sampler.h"
#include "eval_test_util.h"

using namespace proreff;
using namespace proreff::test;

namespace {

constexpr int kDim = 8;

class PointwiseTest : public ScratchDirTest {
  protected:
    void SetUp() override {
        ScratchDirTest::SetUp();
        std::mt19937 rng(8);
        writeCloud(dir_ / "scene", kDim, 3,
                   twoRegionScene(kDim, 60, 90, axis(kDim, 0), axis(kDim, 4), rng, 3));
        clouds_ = {std::make_shared<const StoredFeatureCloud>(dir_ / "scene")};
    }
    std::vector<std::shared_ptr<const StoredFeatureCloud>> clouds_;
};

}  // namespace

TEST_F(PointwiseTest, ConstantFieldGivesTheTargetsCosinesOverAllTriplets) {
    FieldModel base = constantField(axis(kDim, 0));
    FieldModel aligned(kDim, 4);
    AlignModel align = constantAlign(kDim, Eigen::Vector3f(0.f, 1.f, 0.f));
    FieldPredictor predictor(&base, &aligned, &align, 1);
    PointwiseOptions o;
    o.points = 7;
    o.seed = 1;
    const std::vector<EvalConfig> configs{EvalConfig::Base, EvalConfig::Aligned,
                                          EvalConfig::AlignedOriginal, EvalConfig::TrainMean};
    const PointwiseResult r = pointwiseEval(clouds_, predictor, configs, o, axis(kDim, 4));
    EXPECT_EQ(r.viewpoints, 3u);
    EXPECT_EQ(r.triplets, 3u * 49u);
    for (EvalConfig c : configs) EXPECT_EQ(r.cosines.at(c).size(), r.triplets);

    // The same triplets as the training sampler draws without augmentation: the targets' first
    // component is the base model's cosine, their fifth the mean baseline's.
    TripletSamplerOptions so;
    so.points = 7;
    so.seed = 1;
    so.rotate = false;
    so.jitter = 0.f;
    const TripletSampler sampler(clouds_, so);
    size_t t = 0;
    for (size_t k = 0; k < 3; ++k) {
        TripletBatch batch;
        sampler.addViewpoint(batch, k, -1, false);
        for (int i = 0; i < batch.numTriplets(); ++i, ++t) {
            const Eigen::VectorXf target = batch.points.col(batch.tIndex[size_t(i)]).normalized();
            EXPECT_NEAR(r.cosines.at(EvalConfig::Base)[t], target(0), 1e-5f);
            EXPECT_NEAR(r.cosines.at(EvalConfig::TrainMean)[t], target(4), 1e-5f);
        }
    }
    EXPECT_NE(r.cosines.at(EvalConfig::Aligned), r.cosines.at(EvalConfig::AlignedOriginal));
    EXPECT_EQ(pointwiseEval(clouds_, predictor, configs, o, axis(kDim, 4)).cosines, r.cosines);
    o.viewpoints = 2;
    EXPECT_EQ(pointwiseViewpointCount(clouds_, o), 2u);
    EXPECT_EQ(pointwiseEval(clouds_, predictor, {EvalConfig::Base}, o).triplets, 2u * 49u);
}

TEST_F(PointwiseTest, RejectsConfigurationsWithoutTheirModelAndOtherEmbeddingSizes) {
    FieldModel base = constantField(axis(kDim, 0));
    FieldPredictor predictor(&base, nullptr, nullptr, 1);
    EXPECT_THROW(pointwiseEval(clouds_, predictor, {EvalConfig::Aligned}, {}), UsageError);
    EXPECT_THROW(pointwiseEval(clouds_, predictor, {EvalConfig::Random}, {}), UsageError);
    EXPECT_THROW(pointwiseEval(clouds_, predictor, {EvalConfig::TrainMean}, {}), UsageError);
    FieldModel wide = constantField(axis(kDim + 1, 0));
    FieldPredictor other(&wide, nullptr, nullptr, 1);
    EXPECT_THROW(pointwiseEval(clouds_, other, {EvalConfig::Base}, {}), DataError);
}
