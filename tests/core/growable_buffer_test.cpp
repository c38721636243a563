// core/util/growable_buffer.h: appends keep every value through many growths, copies are deep,
// moves leave the source empty.
#include <gtest/gtest.h>

#include <cstdint>
#include <numeric>
#include <vector>

#include "core/util/growable_buffer.h"

using proreff::GrowableBuffer;

namespace {

TEST(GrowableBuffer, AppendsKeepEveryValueThroughGrowth) {
    GrowableBuffer<uint16_t> b;
    EXPECT_TRUE(b.empty());
    EXPECT_EQ(b.data(), nullptr);
    std::vector<uint16_t> expected;
    std::vector<uint16_t> row(768);
    size_t growths = 0, capacity = 0;
    for (int r = 0; r < 3000; ++r) {  // 4.6 MB: past the C library's mmap threshold
        std::iota(row.begin(), row.end(), uint16_t(r * 7));
        b.append(row.data(), row.size());
        expected.insert(expected.end(), row.begin(), row.end());
        growths += b.capacity() != capacity;
        capacity = b.capacity();
        ASSERT_GE(b.capacity(), b.size());
    }
    ASSERT_EQ(b.size(), expected.size());
    EXPECT_TRUE(std::equal(expected.begin(), expected.end(), b.data()));
    EXPECT_LT(growths, 20u) << "capacity should grow geometrically";
    b.append(row.data(), 0);
    EXPECT_EQ(b.size(), expected.size());
}

TEST(GrowableBuffer, CopiesAreDeepAndMovesLeaveTheSourceEmpty) {
    GrowableBuffer<float> a;
    const float v[3] = {1.f, 2.f, 3.f};
    a.append(v, 3);
    GrowableBuffer<float> copy(a);
    copy.data()[0] = 9.f;
    EXPECT_EQ(a.data()[0], 1.f);
    EXPECT_EQ(copy.size(), 3u);
    GrowableBuffer<float> assigned;
    assigned.append(v, 1);
    assigned = a;
    EXPECT_EQ(assigned.size(), 3u);
    EXPECT_EQ(assigned.data()[2], 3.f);
    GrowableBuffer<float> moved(std::move(a));
    EXPECT_EQ(moved.size(), 3u);
    EXPECT_EQ(a.size(), 0u);  // NOLINT(bugprone-use-after-move): the moved-from state is promised
    EXPECT_EQ(a.data(), nullptr);
    a = std::move(moved);
    EXPECT_EQ(a.data()[1], 2.f);
    a.append(v, 3);
    EXPECT_EQ(a.size(), 6u);
}

}  // namespace
