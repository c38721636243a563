// The stand-ins' language prior is their own: related to the generator's placement rules, but
// measurably different, and it is what the world's text queries carry.
#include <gtest/gtest.h>

#include <map>

#include "core/features/language_prior.h"
#include "core/features/synth_encoder.h"
#include "core/synthhouse/catalogue.h"
#include "core/synthhouse/prior_agreement.h"
#include "core/synthhouse/synth_encoders.h"
#include "core/synthhouse/world_fingerprint.h"

namespace proreff {
namespace {

double weightOf(const LanguagePrior& table, const std::string& category, const std::string& room) {
    for (const auto& [c, rooms] : table)
        if (c == category)
            for (const auto& [r, w] : rooms)
                if (r == room) return w;
    return 0;
}

TEST(LanguagePrior, CoversEveryTargetWithNormalisedWeights) {
    const LanguagePrior prior = languagePrior();
    for (const std::string& target : synthCatalogue().targetCategories()) {
        double total = 0;
        for (const auto& [c, rooms] : prior)
            if (c == target)
                for (const auto& [r, w] : rooms) total += w;
        EXPECT_NEAR(total, 1.0, 1e-9) << target;
    }
    EXPECT_EQ(languagePrior().size(), writtenLanguagePrior().size());
}

TEST(LanguagePrior, CorruptionIsSeededAndImperfect) {
    const LanguagePrior a = languagePrior(), b = languagePrior();
    EXPECT_EQ(a, b);
    LanguagePriorCorruption other;
    other.seed = 7;
    EXPECT_NE(languagePrior(other), a);
    LanguagePriorCorruption none;
    none.dropRate = 0;
    none.spuriousRate = 0;
    const LanguagePrior clean = languagePrior(none);
    // Without corruption: the written table, renormalised.
    EXPECT_NEAR(weightOf(clean, "kettle", "k"), 0.85, 1e-9);
    size_t dropped = 0, added = 0;
    for (const auto& [c, rooms] : writtenLanguagePrior())
        for (const auto& [r, w] : rooms) dropped += weightOf(a, c, r) == 0;
    for (const auto& [c, rooms] : a)
        for (const auto& [r, w] : rooms) added += weightOf(writtenLanguagePrior(), c, r) == 0;
    EXPECT_GT(dropped, 5u);
    EXPECT_GT(added, 3u);
}

TEST(LanguagePrior, AgreesWithThePlacementRulesOnlyRoughly) {
    const PriorAgreement a = measurePriorAgreement();
    EXPECT_EQ(a.categories.size(), synthCatalogue().targetCategories().size());
    EXPECT_EQ(a.rooms.size(), synthCatalogue().rooms.size());
    // Related (a real prior knows kettles are in kitchens) but clearly not the generator's table.
    EXPECT_GT(a.correlation, 0.3);
    EXPECT_LT(a.correlation, 0.8);
    EXPECT_GT(a.missing, 10u);
    EXPECT_GT(a.spurious, 5u);
    EXPECT_EQ(a.shared + a.missing, a.placed);
    EXPECT_EQ(a.shared + a.spurious, a.written);
    // The generator's own table would agree perfectly: the measure can tell.
    const PriorAgreement self = measurePriorAgreement(synthCatalogue().categoryRoomPrior());
    EXPECT_NEAR(self.correlation, 1.0, 1e-9);
    EXPECT_EQ(self.missing + self.spurious, 0u);
}

/// The similarity of the world's text query for `category` to an unrelated wall patch in `room`.
float wallSimilarity(const Encoder& enc, const std::string& category, const std::string& room) {
    const cv::Mat ids(37, 37, CV_16UC1, cv::Scalar(1));
    const std::vector<InstanceInfo> infos{{"", "", 0}, {"wall", room, 11}};
    EncoderInput in;
    in.instance = ids;
    in.instances = &infos;
    const PatchGrid g = enc.encode(in);
    return Eigen::Map<const Eigen::VectorXf>(g.patch(18, 18), g.dim).dot(enc.encodeText(category));
}

TEST(LanguagePrior, TheWorldsTextQueriesCarryItNotThePlacementRules) {
    const auto enc = createWorldEncoder("synth-dino", 0, {1.f, 1.f, 0.f});
    const auto placed = synthCatalogue().categoryRoomPrior();
    const LanguagePrior prior = languagePrior();
    // Rooms the prior knows and the generator never uses light up; rooms the generator uses and
    // the prior forgot stay dark (means over every such pair: single pairs carry random cross
    // terms of about +-0.03).
    double spurious = 0, forgotten = 0;
    size_t nSpurious = 0, nForgotten = 0;
    for (const auto& [category, rooms] : prior)
        for (const auto& [room, w] : rooms)
            if (weightOf(placed, category, room) == 0)
                spurious += wallSimilarity(*enc, category, room), ++nSpurious;
    for (const auto& [category, rooms] : placed)
        for (const auto& [room, w] : rooms)
            if (room != "*" && weightOf(prior, category, room) == 0)
                forgotten += wallSimilarity(*enc, category, room), ++nForgotten;
    ASSERT_GT(nSpurious, 0u);
    ASSERT_GT(nForgotten, 0u);
    EXPECT_GT(spurious / double(nSpurious), forgotten / double(nForgotten) + 0.04);
    EXPECT_LT(forgotten / double(nForgotten), 0.02);
}

TEST(EncoderFingerprint, ChangesWithTheWorldsKnobs) {
    const std::string base = encoderFingerprint("synth-dino");
    EXPECT_EQ(base, encoderFingerprint("synth-dino", SynthEncoderKnobs{}));
    EXPECT_NE(base, encoderFingerprint("synth-dino", {2.f, 1.f, 0.004f}));
    EXPECT_NE(base, encoderFingerprint("synth-dino", {1.f, 0.5f, 0.004f}));
    EXPECT_NE(base, encoderFingerprint("synth-dino", {1.f, 1.f, 0.f}));
}

}  // namespace
}  // namespace proreff
