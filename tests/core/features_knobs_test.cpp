// The world's confusion knobs on hand-made scenes: distractor phantoms, the prior strength, the
// noise scale, and the confusion table that measures them.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <numeric>

#include "core/errors.h"
#include "core/features/confusion.h"
#include "core/features/synth_encoder.h"
#include "features_scenes.h"

namespace proreff {
namespace {

using test::inputOf;

SynthEncoderConfig dinoWith(const SynthEncoderKnobs& knobs) {
    SynthEncoderConfig c = SynthEncoderConfig::dino();
    c.applyKnobs(knobs);
    c.distractorCategories = {"remote", "towel"};
    return c;
}

/// Patches of a spin of `views` kitchen views whose similarity to `text` exceeds `tau`.
size_t patchesAbove(const SynthEncoder& enc, const std::string& text, float tau, int views) {
    const auto scene = test::kitchenScene(0);
    const Eigen::VectorXf q = enc.encodeText(text);
    size_t n = 0;
    for (int v = 0; v < views; ++v) {
        const PatchGrid g = enc.encode(inputOf(scene, uint64_t(v)));
        for (int r = 0; r < g.rows; ++r)
            for (int c = 0; c < g.cols; ++c)
                n += Eigen::Map<const Eigen::VectorXf>(g.patch(r, c), g.dim).dot(q) > tau;
    }
    return n;
}

TEST(EncoderKnobs, DistractorsPutUnrelatedPatchesAboveTau) {
    // No remote or towel in the scene: without distractors nothing comes near their texts.
    const SynthEncoder clean(dinoWith({1.f, 1.f, 0.f}));
    EXPECT_EQ(patchesAbove(clean, "remote", 0.3f, 4) + patchesAbove(clean, "towel", 0.3f, 4), 0u);
    const SynthEncoder confused(dinoWith({1.f, 1.f, 0.05f}));
    const size_t fooled =
        patchesAbove(confused, "remote", 0.3f, 4) + patchesAbove(confused, "towel", 0.3f, 4);
    // 4 x 1369 patches at 5%: about 270 phantoms; most clear tau, few reach tau_stop.
    EXPECT_GT(fooled, 120u);
    EXPECT_LT(fooled, 300u);
    EXPECT_LT(
        patchesAbove(confused, "remote", 0.55f, 4) + patchesAbove(confused, "towel", 0.55f, 4),
        fooled / 4);
    // The kettle's own patches are untouched by a rate of 0 and stay the same encoder otherwise.
    const auto scene = test::kitchenScene(0);
    const PatchGrid a = clean.encode(inputOf(scene, 7)), b = clean.encode(inputOf(scene, 7));
    EXPECT_EQ(a.data, b.data);
}

TEST(EncoderKnobs, PriorStrengthMovesTheRoomContextOfTheText) {
    const auto scene = test::kitchenScene(0);
    const SynthEncoder none(dinoWith({1.f, 0.f, 0.f}), test::kitchenPrior());
    const SynthEncoder full(dinoWith({1.f, 1.f, 0.f}), test::kitchenPrior());
    const SynthEncoder strong(dinoWith({1.f, 2.f, 0.f}), test::kitchenPrior());
    const PatchGrid g = full.encode(inputOf(scene, 1));  // knobs of the text side only
    const Eigen::Map<const Eigen::VectorXf> wall(g.patch(1, 30), g.dim);
    const float s0 = wall.dot(none.encodeText("kettle"));
    const float s1 = wall.dot(full.encodeText("kettle"));
    const float s2 = wall.dot(strong.encodeText("kettle"));
    EXPECT_LT(s0, 0.06f);
    EXPECT_GT(s1, s0 + 0.1f);
    EXPECT_GT(s2, s1 + 0.05f);
    // Strength 0 is the same text as no prior at all.
    const SynthEncoder noPrior(dinoWith({1.f, 1.f, 0.f}));
    EXPECT_TRUE(none.encodeText("kettle").isApprox(noPrior.encodeText("kettle"), 1e-5f));
}

TEST(EncoderKnobs, NoiseScaleSpreadsTheSimilarities) {
    const auto scene = test::kitchenScene(0);
    auto spread = [&](float noise) {
        const SynthEncoder enc(dinoWith({noise, 1.f, 0.f}), test::kitchenPrior());
        const Eigen::VectorXf q = enc.encodeText("kettle");
        std::vector<float> s;
        for (int v = 0; v < 8; ++v) {
            const PatchGrid g = enc.encode(inputOf(scene, uint64_t(v)));
            s.push_back(Eigen::Map<const Eigen::VectorXf>(g.patch(5, 5), g.dim).dot(q));
        }
        const float mean = std::accumulate(s.begin(), s.end(), 0.f) / float(s.size());
        float var = 0;
        for (float x : s) var += (x - mean) * (x - mean);
        return std::make_pair(mean, var / float(s.size()));
    };
    const auto [m1, v1] = spread(1.f);
    const auto [m3, v3] = spread(3.f);
    EXPECT_GT(v3, 2.f * v1);
    EXPECT_LT(m3, m1 - 0.05f);  // more noise, weaker match of a close-up
}

TEST(EncoderKnobs, ValidateNamesTheKnob) {
    EXPECT_NO_THROW((SynthEncoderKnobs{}.validate()));
    try {
        SynthEncoderKnobs{1.f, 1.f, 1.5f}.validate();
        FAIL() << "accepted a distractor rate of 1.5";
    } catch (const UsageError& e) {
        EXPECT_NE(std::string(e.what()).find("distractor rate"), std::string::npos);
    }
    EXPECT_THROW((SynthEncoderKnobs{-1.f, 1.f, 0.f}.validate()), UsageError);
    EXPECT_THROW((SynthEncoderKnobs{1.f, NAN, 0.f}.validate()), UsageError);
    SynthEncoderConfig c = SynthEncoderConfig::dino();
    c.distractorRate = 0.1f;  // no categories to resemble
    EXPECT_THROW(SynthEncoder{c}, std::invalid_argument);
}

TEST(Confusion, CountsOffTargetPointsAndFalseStops) {
    const auto scene = test::kitchenScene(0);
    const std::vector<std::string> targets{"kettle", "pot", "remote"};
    auto table = [&](float rate) {
        const SynthEncoder enc(dinoWith({1.f, 1.f, rate}), test::kitchenPrior());
        ConfusionAccumulator acc(enc, targets);
        std::vector<EncoderInput> inputs;
        std::vector<PatchGrid> grids;
        for (int v = 0; v < 6; ++v) {
            inputs.push_back(inputOf(scene, uint64_t(v)));
            grids.push_back(enc.encode(inputs.back()));
        }
        acc.addSpin(inputs, grids, {true, true, true}, "spin");
        acc.addSpin(inputs, grids, {true, false, false}, "spin");  // only the kettle counts
        return acc.results();
    };
    const auto clean = table(0.f);
    ASSERT_EQ(clean.size(), 3u);
    EXPECT_EQ(clean[0].viewpoints, 2u);
    EXPECT_EQ(clean[1].viewpoints, 1u);
    EXPECT_EQ(clean[0].patches, 2u * 6 * 37 * 37);
    // The big kettle passes the stop test on itself; nothing else reaches the kettle's tau_stop.
    EXPECT_EQ(clean[0].stopViewpoints, 2u);
    EXPECT_EQ(clean[0].falseStopViewpoints, 0u);
    EXPECT_GT(clean[0].aboveStop, 100u);
    EXPECT_EQ(clean[0].aboveStopOff, 0u);
    // Above tau, the pot (a look-alike of the kettle) is the only thing off the kettle.
    EXPECT_GT(clean[0].aboveTauOff, 0u);
    EXPECT_EQ(clean[0].aboveTauOff, clean[0].aboveTauLookAlike);
    // The remote is in no patch: with no distractor nothing passes.
    EXPECT_EQ(clean[2].aboveTau, 0u);
    EXPECT_DOUBLE_EQ(clean[2].offShareTau(), 0.0);
    // Distractors move the remote's row: every point above tau is off the target.
    const auto confused = table(0.05f);
    EXPECT_GT(confused[2].aboveTau, 10u);
    EXPECT_EQ(confused[2].aboveTauOff, confused[2].aboveTau);
    EXPECT_DOUBLE_EQ(confused[2].offShareTau(), 1.0);
    EXPECT_EQ(confused[2].aboveTauLookAlike, 0u);
}

TEST(Confusion, RejectsMismatchedSpins) {
    const SynthEncoder enc(SynthEncoderConfig::dino());
    ConfusionAccumulator acc(enc, {"kettle"});
    const auto scene = test::kitchenScene(0);
    std::vector<EncoderInput> inputs{inputOf(scene, 1)};
    std::vector<PatchGrid> grids;
    EXPECT_THROW(acc.addSpin(inputs, grids, {true}, "spin 3"), DataError);
    grids.push_back(enc.encode(inputs[0]));
    EXPECT_THROW(acc.addSpin(inputs, grids, {true, false}, "spin 3"), DataError);
    grids[0].dim = 5;
    try {
        acc.addSpin(inputs, grids, {true}, "spin 3");
        FAIL();
    } catch (const DataError& e) {
        EXPECT_NE(std::string(e.what()).find("spin 3"), std::string::npos);
    }
}

}  // namespace
}  // namespace proreff
