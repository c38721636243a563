#pragma once
// One calibration table for many targets: the per-target reports of core/features/calibration.h
// pooled row by row, with the spread of the per-target means.
#include <cstddef>
#include <string>
#include <vector>

#include "core/features/calibration.h"

namespace proreff {

struct PooledCalibrationBucket {
    CalibrationRow row = CalibrationRow::Elsewhere;
    std::string label;
    bool hasBand = false;
    float bandLow = 0, bandHigh = 0;
    size_t count = 0;    ///< patches over all targets
    size_t targets = 0;  ///< targets with patches in this row
    /// Count-weighted means over the targets of their row mean, p5, median and p95 (the pooled
    /// quantiles are therefore averages of per-target quantiles). 0 when count == 0.
    float mean = 0, p5 = 0, median = 0, p95 = 0;
    float meanMin = 0, meanMax = 0;  ///< smallest and largest per-target mean (0 when count == 0)

    /// True when the row has a band, patches, and the pooled mean lies inside the band.
    bool meanInBand() const;
};

struct PooledCalibration {
    std::string encoder;
    std::vector<std::string> targets;              ///< the pooled reports' targets, in order
    std::vector<PooledCalibrationBucket> buckets;  ///< kCalibrationRows entries, row order

    const PooledCalibrationBucket& bucket(CalibrationRow row) const {
        return buckets[static_cast<size_t>(row)];
    }
    /// A Markdown table: row, band, mean, p5, median, p95, patches, targets, the range of the
    /// per-target means, whether the mean is in band.
    std::string toMarkdown() const;
};

/// Pools reports of one encoder. Throws std::invalid_argument when `reports` is empty, a report
/// does not have kCalibrationRows buckets in row order, or the encoders differ.
PooledCalibration poolCalibration(const std::vector<CalibrationReport>& reports);

}  // namespace proreff
