#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <vector>

#include "core/util/parallel.h"
#include "core/util/progress.h"
#include "core/util/rng.h"

using namespace proreff;

TEST(ParallelFor, VisitsEveryIndexOnce) {
    std::vector<std::atomic<int>> hits(1000);
    parallelFor(
        hits.size(), [&](size_t i) { hits[i]++; }, 2);
    for (auto& h : hits) EXPECT_EQ(h.load(), 1);
}

TEST(ParallelFor, RethrowsTheWorkersException) {
    EXPECT_THROW(parallelFor(
                     100,
                     [](size_t i) {
                         if (i == 37) throw std::runtime_error("boom");
                     },
                     2),
                 std::runtime_error);
}

TEST(ProgressBar, LineShowsCountRateAndEta) {
    const std::string half = ProgressBar::formatLine("gen", "images", 50, 100, 10.0, false, "ok");
    EXPECT_NE(half.find("50/100 images"), std::string::npos) << half;
    EXPECT_NE(half.find("5.0/s"), std::string::npos) << half;
    EXPECT_NE(half.find("ETA 00:10"), std::string::npos) << half;
    EXPECT_NE(half.find("[##############..............]"), std::string::npos) << half;
    EXPECT_NE(half.find("  ok"), std::string::npos) << half;
    const std::string slow = ProgressBar::formatLine("gen", "images", 1, 7201, 1.0, false);
    EXPECT_NE(slow.find("ETA 2:00:00"), std::string::npos) << slow;
}

// The published FNV-1a 64 test vectors: the bootstrap's seeds come from this hash, not
// std::hash, so a table's intervals are the same with every standard library (issue 22, item 4).
TEST(HashText, IsFnv1a64) {
    EXPECT_EQ(proreff::hashText(""), 0xcbf29ce484222325ull);
    EXPECT_EQ(proreff::hashText("a"), 0xaf63dc4c8601ec8cull);
    EXPECT_EQ(proreff::hashText("foobar"), 0x85944171f73967e8ull);
    EXPECT_EQ(proreff::hashText("bar", proreff::hashText("foo")), proreff::hashText("foobar"));
}
