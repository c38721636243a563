#include "app/studio/background_jobs.h"

#include <algorithm>
#include <chrono>
#include <exception>

namespace proreff::app {

BackgroundJobs::~BackgroundJobs() {
    for (Job& j : jobs_)
        if (j.delivery.valid()) j.delivery.wait();
}

bool BackgroundJobs::running(const std::string& key) const {
    return std::any_of(jobs_.begin(), jobs_.end(), [&](const Job& j) { return j.key == key; });
}

void BackgroundJobs::takeIn(Job& job) {
    std::function<void()> deliver;
    try {
        deliver = job.delivery.get();
    } catch (const std::exception& e) {
        if (!job.failed) throw;
        job.failed(e.what());
        return;
    }
    deliver();
}

void BackgroundJobs::poll() {
    std::vector<Job> finished;
    for (auto it = jobs_.begin(); it != jobs_.end();) {
        if (it->delivery.wait_for(std::chrono::seconds(0)) == std::future_status::ready) {
            finished.push_back(std::move(*it));
            it = jobs_.erase(it);
        } else {
            ++it;
        }
    }
    // Taken out first: a callback may start the next job under its key. Every finished job is
    // taken in even when one fails; the first error is rethrown after.
    std::exception_ptr error;
    for (Job& j : finished) {
        try {
            takeIn(j);
        } catch (...) {
            if (!error) error = std::current_exception();
        }
    }
    if (error) std::rethrow_exception(error);
}

void BackgroundJobs::wait(const std::string& key) {
    const auto it =
        std::find_if(jobs_.begin(), jobs_.end(), [&](const Job& j) { return j.key == key; });
    if (it == jobs_.end()) return;
    Job job = std::move(*it);
    jobs_.erase(it);
    job.delivery.wait();
    takeIn(job);
}

void BackgroundJobs::wait() {
    while (!jobs_.empty()) wait(jobs_.front().key);
}

std::string BackgroundJobs::labels() const {
    std::string out;
    for (const Job& j : jobs_)
        if (!j.label.empty()) out += (out.empty() ? "" : ", ") + j.label;
    return out;
}

}  // namespace proreff::app
