#pragma once
// Percentile bootstrap intervals for the benchmark's tables: resampling challenges with
// replacement, so an interval says how much a rate could move with another draw of challenges.
#include <cstdint>
#include <limits>
#include <vector>

namespace proreff {

struct Interval {
    double lo = std::numeric_limits<double>::quiet_NaN();
    double hi = std::numeric_limits<double>::quiet_NaN();
};

/// The `level` (default 95%) percentile bootstrap interval of the mean of `values`, from
/// `resamples` resamples drawn with a generator seeded by `seed` (same input, same interval).
/// NaN bounds for an empty list; [v, v] for one value.
Interval bootstrapMean(const std::vector<double>& values, uint64_t seed, int resamples = 2000,
                       double level = 0.95);

/// The `level` percentile interval of bootstrap statistics (non-finite ones left out; NaN bounds
/// when none remains).
Interval percentileInterval(std::vector<double> statistics, double level = 0.95);

}  // namespace proreff
