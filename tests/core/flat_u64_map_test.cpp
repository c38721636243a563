// core/util/flat_u64_map.h against std::unordered_map: the same answers through many growths,
// an insert of a present key keeps the old value, absent keys are not found.
#include <gtest/gtest.h>

#include <random>
#include <unordered_map>

#include "core/util/flat_u64_map.h"

using proreff::FlatU64Map;

TEST(FlatU64Map, AnswersLikeAnUnorderedMapThroughGrowth) {
    FlatU64Map<int> map;
    std::unordered_map<uint64_t, int> reference;
    EXPECT_EQ(map.find(5), nullptr);
    std::mt19937_64 rng(3);
    for (int i = 0; i < 200000; ++i) {
        // Dense keys (neighbouring voxels) and wide random ones.
        const uint64_t key = (i % 2) ? uint64_t(i / 2) : (rng() >> 1);
        const bool inserted = map.insert(key, i);
        EXPECT_EQ(inserted, reference.emplace(key, i).second);
    }
    EXPECT_EQ(map.size(), reference.size());
    for (const auto& [key, value] : reference) {
        const int* found = map.find(key);
        ASSERT_NE(found, nullptr) << key;
        EXPECT_EQ(*found, value);
    }
    for (int i = 0; i < 1000; ++i) {
        const uint64_t absent = uint64_t(1) << 62 | uint64_t(i);
        if (!reference.count(absent)) EXPECT_EQ(map.find(absent), nullptr);
    }
    EXPECT_FALSE(map.insert(0, -1));
    EXPECT_EQ(*map.find(0), reference.at(0));
    EXPECT_GE(map.memoryBytes(), 2 * map.size() * sizeof(uint64_t));
}
