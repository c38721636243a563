#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <vector>

#include "core/util/parallel.h"
#include "core/util/progress.h"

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
