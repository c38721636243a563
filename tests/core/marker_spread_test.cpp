// Marks moved up until their boxes are free (core/geometry/marker_spread.h).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/geometry/marker_spread.h"

using namespace proreff;

namespace {

bool anyMeet(const std::vector<Eigen::Vector2f>& p, float w, float h) {
    for (size_t i = 0; i < p.size(); ++i)
        for (size_t j = i + 1; j < p.size(); ++j)
            if (std::abs(p[i].x() - p[j].x()) < w && std::abs(p[i].y() - p[j].y()) < h) return true;
    return false;
}

}  // namespace

TEST(MarkerSpread, FreeMarksStayAndCrowdedOnesMoveUpInPriorityOrder) {
    const float r = 16, label = 14;
    const std::vector<Eigen::Vector2f> apart = {{100, 300}, {200, 300}, {300, 300}};
    EXPECT_EQ(spreadMarks(apart, r, label), apart);

    // Three marks on one spot and one a little to the side: the first in the order keeps its
    // place, the others stack above it, none overlapping.
    const std::vector<Eigen::Vector2f> crowded = {{500, 300}, {500, 300}, {505, 310}, {800, 300}};
    const std::vector<Eigen::Vector2f> out = spreadMarks(crowded, r, label, {2, 0, 1, 3});
    EXPECT_EQ(out[2], crowded[2]);
    EXPECT_EQ(out[3], crowded[3]);
    EXPECT_FALSE(anyMeet(out, 2 * r + 2, 2 * r + label + 2));
    for (int i : {0, 1}) {
        EXPECT_LT(out[size_t(i)].y(), crowded[size_t(i)].y()) << i;  // up, never sideways
        EXPECT_EQ(out[size_t(i)].x(), crowded[size_t(i)].x()) << i;
    }
    EXPECT_TRUE(anyMeet(crowded, 2 * r + 2, 2 * r + label + 2));
}

// Many marks, many on one spot, at coordinates whose sums round (a human-study screen hung in
// this loop once): it ends, and no two boxes meet beyond rounding.
TEST(MarkerSpread, EndsAndSeparatesManyCrowdedMarks) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> x(0.f, 1280.f), y(100.f, 720.f);
    std::vector<Eigen::Vector2f> at;
    for (int i = 0; i < 60; ++i) at.emplace_back(x(rng), y(rng));
    for (int i = 0; i < 20; ++i) at.emplace_back(640.37f, 471.13f);
    const float r = 16, label = 17.f / 3.f;
    const std::vector<Eigen::Vector2f> out = spreadMarks(at, r, label);
    ASSERT_EQ(out.size(), at.size());
    EXPECT_FALSE(anyMeet(out, 2 * r + 2 - 0.01f, 2 * r + label + 2 - 0.1f));
}
