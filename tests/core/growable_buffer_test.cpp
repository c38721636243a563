// core/util/growable_buffer.h: appends keep every value through many growths, copies are deep,
// moves leave the source empty; past kMapBytes a buffer lives in its own mapping.
#include <gtest/gtest.h>

#include <cstdint>
#include <numeric>
#include <vector>

#include "core/util/growable_buffer.h"
#include "core/util/mapping_pool.h"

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
        ASSERT_EQ(b.mapped(), b.capacity() * sizeof(uint16_t) >= b.kMapBytes) << r;
    }
    EXPECT_TRUE(b.mapped());  // grown past kMapBytes: its own mapping, moved by mremap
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

    // The same for mapped buffers: a copy gets its own mapping, a move takes the mapping along.
    std::vector<float> big(GrowableBuffer<float>::kMapBytes / sizeof(float) + 10);
    std::iota(big.begin(), big.end(), 0.f);
    GrowableBuffer<float> m;
    m.append(big.data(), big.size());
    ASSERT_TRUE(m.mapped());
    GrowableBuffer<float> mc(m);
    EXPECT_TRUE(mc.mapped());
    EXPECT_NE(mc.data(), m.data());
    EXPECT_TRUE(std::equal(big.begin(), big.end(), mc.data()));
    GrowableBuffer<float> mm(std::move(m));
    EXPECT_TRUE(mm.mapped());
    EXPECT_FALSE(m.mapped());  // NOLINT(bugprone-use-after-move)
    mm = std::move(mc);
    EXPECT_EQ(mm.data()[big.size() - 1], big.back());
}

// A released mapping goes back to core/util/mapping_pool.h and the next large buffer takes it
// (a new episode's map reuses the last one's faulted-in pages), holding its own values.
TEST(GrowableBuffer, ReleasedMappingsAreReusedByTheNextBuffer) {
    std::vector<uint16_t> row(768);
    const auto fill = [&](GrowableBuffer<uint16_t>& b, uint16_t seed) {
        for (int r = 0; r < 1500; ++r) {  // 2.3 MB: mapped
            std::iota(row.begin(), row.end(), uint16_t(seed + r));
            b.append(row.data(), row.size());
        }
    };
    const size_t before = proreff::mapping_pool::keptBytes();
    {
        GrowableBuffer<uint16_t> a;
        fill(a, 1);
        ASSERT_TRUE(a.mapped());
    }
    const size_t kept = proreff::mapping_pool::keptBytes();
    // (a may have taken mappings kept by earlier tests in this process: they came back with it.)
    EXPECT_GT(kept, size_t(0)) << "the released mapping was unmapped, not kept";
    EXPECT_GE(kept, before);
    GrowableBuffer<uint16_t> b;
    fill(b, 5);
    EXPECT_LT(proreff::mapping_pool::keptBytes(), kept) << "the next buffer mapped anew";
    for (int r = 0; r < 1500; r += 499)
        for (int e = 0; e < 768; e += 97)
            ASSERT_EQ(b.data()[size_t(r) * 768 + size_t(e)], uint16_t(5 + r + e)) << r << " " << e;
}

}  // namespace
