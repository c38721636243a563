#include "core/util/progress.h"

#include <fmt/core.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace proreff {

namespace {

std::string formatDuration(double s) {
    if (s < 0 || s > 1e7) return "--:--";
    const auto t = static_cast<long>(s + 0.5);
    if (t >= 3600) return fmt::format("{}:{:02}:{:02}", t / 3600, (t / 60) % 60, t % 60);
    return fmt::format("{:02}:{:02}", t / 60, t % 60);
}

}  // namespace

ProgressBar::ProgressBar(std::string label, size_t total, std::string unit)
    : label_(std::move(label)),
      unit_(std::move(unit)),
      total_(total),
      tty_(isatty(fileno(stderr)) != 0),
      start_(std::chrono::steady_clock::now()),
      lastDraw_(start_) {}

ProgressBar::~ProgressBar() {
    finish();
}

double ProgressBar::elapsedSeconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void ProgressBar::advance(size_t n, const std::string& status) {
    done_ += n;
    if (!status.empty()) status_ = status;
    const auto now = std::chrono::steady_clock::now();
    if (tty_ && now - lastDraw_ > std::chrono::milliseconds(100)) {
        lastDraw_ = now;
        draw(false);
    }
}

void ProgressBar::finish() {
    if (finished_) return;
    finished_ = true;
    draw(true);
}

std::string ProgressBar::formatLine(const std::string& label, const std::string& unit, size_t done,
                                    size_t total, double elapsed, bool final,
                                    const std::string& status) {
    const double rate = elapsed > 0 ? static_cast<double>(done) / elapsed : 0.0;
    const double frac = total ? std::min(1.0, static_cast<double>(done) / total) : 1.0;
    const double eta = rate > 0 ? static_cast<double>(total - std::min(done, total)) / rate : -1;
    constexpr int width = 28;
    std::string bar(static_cast<size_t>(frac * width), '#');
    bar.resize(width, '.');
    std::string line =
        fmt::format("{} [{}] {}/{} {} {:.1f}/s {} ETA {}", label, bar, done, total, unit, rate,
                    formatDuration(elapsed), final ? "00:00" : formatDuration(eta));
    if (!status.empty()) line += "  " + status;
    return line;
}

void ProgressBar::draw(bool final) {
    const std::string line =
        formatLine(label_, unit_, done_, total_, elapsedSeconds(), final, status_);
    if (tty_) {
        fmt::print(stderr, "\r{}\033[K{}", line, final ? "\n" : "");
    } else if (final) {
        fmt::print(stderr, "{}\n", line);
    }
    std::fflush(stderr);
}

}  // namespace proreff
