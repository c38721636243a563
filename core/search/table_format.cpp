#include "core/search/table_format.h"

#include <fmt/core.h>

#include <cmath>

namespace proreff {

std::string percent(double v) {
    return std::isfinite(v) ? fmt::format("{:.1f}", 100 * v) : "-";
}

std::string signedPoints(double v) {
    return std::isfinite(v) ? fmt::format("{:+.1f}", 100 * v) : "-";
}

std::string interval(const Interval& i) {
    return std::isfinite(i.lo) ? fmt::format("[{:.1f}, {:.1f}]", 100 * i.lo, 100 * i.hi) : "-";
}

}  // namespace proreff
