#pragma once
// Work the studio runs off the UI thread: each job computes a result on its own thread and hands
// it to a callback on the UI thread when poll() or wait() takes it in, so whatever owns the
// result (a colouring, the studio) sets it without locks. A job has a key (one job per key runs
// at a time) and a label the status bar shows.
#include <functional>
#include <future>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

namespace proreff::app {

class BackgroundJobs {
  public:
    BackgroundJobs() = default;
    /// Waits for the jobs still running; their results are dropped (no callback runs).
    ~BackgroundJobs();
    BackgroundJobs(const BackgroundJobs&) = delete;
    BackgroundJobs& operator=(const BackgroundJobs&) = delete;

    /// Runs `work` (may be move-only) on a new thread under `key`, labelled `label`;
    /// `done(result)` (copyable) runs on the UI thread when the job is taken in. An exception of
    /// work goes to `failed(message)` when given, else poll() / wait() rethrow it. A job running
    /// under the same key is waited for and taken in first, so the newest request is the one that
    /// ends last.
    template <class Work, class Done>
    void start(const std::string& key, std::string label, Work work, Done done,
               std::function<void(const std::string&)> failed = {}) {
        using T = std::invoke_result_t<Work&>;
        wait(key);
        auto delivery = std::async(
            std::launch::async, [work = std::move(work), done = std::move(done)]() mutable {
                auto result = std::make_shared<T>(work());
                return std::function<void()>(
                    [done = std::move(done), result]() mutable { done(std::move(*result)); });
            });
        jobs_.push_back({key, std::move(label), std::move(delivery), std::move(failed)});
    }

    /// True while a job runs (or waits to be taken in) under key.
    bool running(const std::string& key) const;
    bool empty() const { return jobs_.empty(); }
    /// Takes in the finished jobs (their callbacks run here); the others keep running. Every
    /// finished job is taken in; then the first error (of a job or a callback) is rethrown.
    void poll();
    /// Waits for every job, the ones their callbacks start included, and takes each in; an error
    /// is rethrown at once (the jobs not yet taken in stay).
    void wait();
    /// Waits for the job under key (when there is one) and takes it in.
    void wait(const std::string& key);
    /// The running jobs' labels joined by ", " ("" when none).
    std::string labels() const;

  private:
    struct Job {
        std::string key, label;
        std::future<std::function<void()>> delivery;
        std::function<void(const std::string&)> failed;
    };
    /// Runs a taken-out job's callback (or failed), rethrowing an unhandled error.
    static void takeIn(Job& job);
    std::vector<Job> jobs_;
};

}  // namespace proreff::app
