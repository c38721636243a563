#pragma once
// Taking in a background job of the studio (a struct with a `std::future` named `result`).
#include <chrono>
#include <future>
#include <optional>

namespace proreff::app {

/// The job when it has finished (with `wait`: once it has), removed from `job`; nullopt while it
/// runs or when there is none.
template <class Job>
std::optional<Job> takeFinished(std::optional<Job>& job, bool wait) {
    if (!job) return std::nullopt;
    if (!wait && job->result.wait_for(std::chrono::seconds(0)) != std::future_status::ready)
        return std::nullopt;
    std::optional<Job> out = std::move(job);
    job.reset();
    return out;
}

}  // namespace proreff::app
