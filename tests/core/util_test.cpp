#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <vector>

#include "core/util/parallel.h"
#include "core/util/progress.h"

using namespace proreff;

TEST(ParallelFor, VisitsEveryIndexOnce) {
    std::vector<std::atomic<int>> hits(1000);
    parallelFor(hits.size(), [&](size_t i) { hits[i]++; }, 2);
    for (auto& h : hits) EXPECT_EQ(h.load(), 1);
}

TEST(ParallelFor, RethrowsTheWorkersException) {
    EXPECT_THROW(parallelFor(100, [](size_t i) {
        if (i == 37) throw std::runtime_error("boom");
    }, 2), std::runtime_error);
}

TEST(ProgressBar, CountsAndTimes) {
    ProgressBar bar("test", 10, "steps");
    for (int i = 0; i < 10; ++i) bar.advance();
    bar.finish();
    EXPECT_GE(bar.elapsedSeconds(), 0.0);
}
