// BackgroundJobs: results reach their callback on the calling (UI) thread, one job per key, errors
// go to `failed` or are rethrown, and wait() takes in the jobs that callbacks start.
#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <thread>

#include "app/studio/background_jobs.h"

using namespace proreff::app;

namespace {

TEST(BackgroundJobs, ResultsReachTheirCallbackOnTheThreadThatTakesThemIn) {
    BackgroundJobs jobs;
    std::atomic<bool> release{false};
    std::thread::id workedOn, doneOn;
    int got = 0;
    jobs.start(
        "a", "computing a",
        [&] {
            workedOn = std::this_thread::get_id();
            while (!release) std::this_thread::yield();
            return 42;
        },
        [&](int v) {
            got = v;
            doneOn = std::this_thread::get_id();
        });
    EXPECT_TRUE(jobs.running("a"));
    EXPECT_FALSE(jobs.running("b"));
    EXPECT_EQ(jobs.labels(), "computing a");
    jobs.poll();  // still running: nothing taken in, poll does not block
    EXPECT_EQ(got, 0);
    release = true;
    jobs.wait();
    EXPECT_EQ(got, 42);
    EXPECT_EQ(doneOn, std::this_thread::get_id());
    EXPECT_NE(workedOn, std::this_thread::get_id());
    EXPECT_TRUE(jobs.empty());
    EXPECT_EQ(jobs.labels(), "");
}

TEST(BackgroundJobs, ANewJobUnderAKeyTakesTheRunningOneInFirst) {
    BackgroundJobs jobs;
    std::vector<int> order;
    jobs.start(
        "k", "first",
        [] {
            std::this_thread::sleep_for(std::chrono::milliseconds(30));
            return 1;
        },
        [&](int v) { order.push_back(v); });
    jobs.start(
        "k", "second", [] { return 2; }, [&](int v) { order.push_back(v); });
    EXPECT_EQ(order, std::vector<int>{1});  // the first was taken in before the second started
    EXPECT_EQ(jobs.labels(), "second");
    jobs.wait("k");
    EXPECT_EQ(order, (std::vector<int>{1, 2}));
}

TEST(BackgroundJobs, ErrorsGoToFailedOrAreRethrown) {
    BackgroundJobs jobs;
    std::string why;
    jobs.start(
        "a", "", []() -> int { throw std::runtime_error("no images"); }, [](int) { FAIL(); },
        [&](const std::string& m) { why = m; });
    jobs.wait();
    EXPECT_EQ(why, "no images");
    jobs.start(
        "b", "", []() -> int { throw std::runtime_error("disk full"); }, [](int) {});
    EXPECT_THROW(jobs.wait(), std::runtime_error);
    EXPECT_TRUE(jobs.empty());
}

TEST(BackgroundJobs, WaitTakesInTheJobsThatCallbacksStart) {
    BackgroundJobs jobs;
    int rounds = 0;
    std::function<void(int)> again = [&](int v) {
        ++rounds;
        if (v < 3)
            jobs.start(
                "k", "again", [v] { return v + 1; }, again);
    };
    jobs.start(
        "k", "again", [] { return 1; }, again);
    jobs.wait();
    EXPECT_EQ(rounds, 3);
    EXPECT_TRUE(jobs.empty());
}

TEST(BackgroundJobs, MoveOnlyWorkAndResultsArriveWhole) {
    BackgroundJobs jobs;
    std::unique_ptr<int> got;
    jobs.start(
        "m", "", [p = std::make_unique<int>(7)]() mutable { return std::move(p); },
        [&](std::unique_ptr<int> p) { got = std::move(p); });
    jobs.wait();
    ASSERT_TRUE(got);
    EXPECT_EQ(*got, 7);
}

}  // namespace
