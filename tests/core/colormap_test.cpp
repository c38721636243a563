#include "core/viz/colormap.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/errors.h"

namespace proreff {
namespace {

float luminance(const Eigen::Vector3f& c) {
    return 0.2126f * c.x() + 0.7152f * c.y() + 0.0722f * c.z();
}

TEST(Colormap, KnownMapsAndUnknownNameListsThem) {
    EXPECT_EQ(knownColormaps(),
              (std::vector<std::string>{"viridis", "magma", "turbo", "coolwarm"}));
    try {
        colormap("jet", 0.5f);
        FAIL();
    } catch (const UsageError& e) {
        const std::string msg = e.what();
        for (const auto& n : knownColormaps()) EXPECT_NE(msg.find(n), std::string::npos);
        EXPECT_NE(msg.find("jet"), std::string::npos);
    }
    EXPECT_THROW(colormapLut("Viridis"), UsageError);
}

TEST(Colormap, ViridisEndpoints) {
    EXPECT_TRUE(colormap("viridis", 0.f).isApprox(Eigen::Vector3f(0x44, 0x01, 0x54) / 255.f));
    EXPECT_TRUE(colormap("viridis", 1.f).isApprox(Eigen::Vector3f(0xfd, 0xe7, 0x25) / 255.f));
}

TEST(Colormap, ClampsOutOfRangeAndNan) {
    for (const auto& n : knownColormaps()) {
        EXPECT_EQ(colormap(n, -3.f), colormap(n, 0.f));
        EXPECT_EQ(colormap(n, 7.f), colormap(n, 1.f));
        EXPECT_EQ(colormap(n, std::nanf("")), colormap(n, 0.f));
    }
}

TEST(Colormap, SequentialMapsRiseInLightness) {
    for (const char* n : {"viridis", "magma"}) {
        float prev = -1.f;
        for (int i = 0; i <= 100; ++i) {
            const float l = luminance(colormap(n, static_cast<float>(i) / 100.f));
            EXPECT_GT(l, prev) << n << " at " << i;
            prev = l;
        }
    }
}

TEST(Colormap, CoolwarmDivergesFromBlueToRedThroughGrey) {
    const Eigen::Vector3f lo = colormap("coolwarm", 0.f), mid = colormap("coolwarm", 0.5f),
                          hi = colormap("coolwarm", 1.f);
    EXPECT_GT(lo.z(), lo.x());
    EXPECT_GT(hi.x(), hi.z());
    EXPECT_LT((mid - Eigen::Vector3f::Constant(mid.mean())).norm(), 0.02f);
    EXPECT_GT(luminance(mid), luminance(lo));
    EXPECT_GT(luminance(mid), luminance(hi));
}

TEST(Colormap, TurboRunsDarkBlueToDarkRed) {
    const Eigen::Vector3f lo = colormap("turbo", 0.f), hi = colormap("turbo", 1.f);
    EXPECT_GT(lo.z(), lo.x());
    EXPECT_GT(hi.x(), 3 * hi.z());
    EXPECT_GT(luminance(colormap("turbo", 0.5f)), luminance(lo) + 0.3f);
}

TEST(Colormap, LutSamplesTheMap) {
    for (const auto& n : knownColormaps()) {
        const auto lut = colormapLut(n);
        for (int i : {0, 1, 77, 128, 254, 255}) {
            const Eigen::Vector3f c = colormap(n, static_cast<float>(i) / 255.f) * 255.f;
            for (int k = 0; k < 3; ++k) EXPECT_NEAR(lut[i][k], c[k], 0.51f) << n << " " << i;
        }
    }
}

}  // namespace
}  // namespace proreff
