#pragma once
// A terminal progress bar on stderr: label, bar, count, rate, elapsed and ETA, redrawn at most
// ten times a second. Quiet (prints only the final line) when stderr is not a terminal.
#include <chrono>
#include <cstddef>
#include <string>

namespace proreff {

class ProgressBar {
  public:
    /// `unit` names what is counted ("images", "viewpoints").
    ProgressBar(std::string label, size_t total, std::string unit = "items");
    ~ProgressBar();
    ProgressBar(const ProgressBar&) = delete;
    ProgressBar& operator=(const ProgressBar&) = delete;

    /// Advances by n; `status` (e.g. "loss 0.31") is shown after the figures.
    void advance(size_t n = 1, const std::string& status = {});
    /// Prints the final line (also done by the destructor).
    void finish();
    double elapsedSeconds() const;

    /// The line drawn for `done` of `total` after `elapsed` seconds (final: no ETA estimate).
    static std::string formatLine(const std::string& label, const std::string& unit, size_t done,
                                  size_t total, double elapsed, bool final,
                                  const std::string& status = {});

  private:
    void draw(bool final);

    std::string label_, unit_, status_;
    size_t total_, done_ = 0;
    bool tty_, finished_ = false;
    std::chrono::steady_clock::time_point start_, lastDraw_;
};

}  // namespace proreff
