#include "core/features/calibration_pool.h"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

namespace proreff {

namespace {

std::string bandText(bool hasBand, float low, float high) {
    if (!hasBand) return "-";
    if (low <= -1.f) return fmt::format("< {:.2f}", high);
    if (high >= 1.f) return fmt::format("> {:.2f}", low);
    return fmt::format("{:.2f} - {:.2f}", low, high);
}

}  // namespace

bool PooledCalibrationBucket::meanInBand() const {
    return hasBand && count > 0 && mean >= bandLow && mean <= bandHigh;
}

PooledCalibration poolCalibration(const std::vector<CalibrationReport>& reports) {
    if (reports.empty()) throw std::invalid_argument("poolCalibration: no reports");
    PooledCalibration out;
    out.encoder = reports.front().encoder;
    for (const CalibrationReport& r : reports) {
        if (r.encoder != out.encoder)
            throw std::invalid_argument(fmt::format(
                "poolCalibration: encoder '{}' differs from '{}'", r.encoder, out.encoder));
        if (r.buckets.size() != size_t(kCalibrationRows))
            throw std::invalid_argument(fmt::format("poolCalibration: report for '{}' has {} rows",
                                                    r.target, r.buckets.size()));
        for (int i = 0; i < kCalibrationRows; ++i)
            if (r.buckets[size_t(i)].row != CalibrationRow(i))
                throw std::invalid_argument(fmt::format(
                    "poolCalibration: report for '{}' has its rows out of order", r.target));
        out.targets.push_back(r.target);
    }
    for (int i = 0; i < kCalibrationRows; ++i) {
        const CalibrationBucket& first = reports.front().buckets[size_t(i)];
        PooledCalibrationBucket p;
        p.row = CalibrationRow(i);
        p.label = first.label;
        p.hasBand = first.hasBand;
        p.bandLow = first.bandLow;
        p.bandHigh = first.bandHigh;
        double mean = 0, p5 = 0, median = 0, p95 = 0;
        for (const CalibrationReport& r : reports) {
            const CalibrationBucket& b = r.buckets[size_t(i)];
            if (b.count == 0) continue;
            const double w = double(b.count);
            mean += w * b.mean;
            p5 += w * b.p5;
            median += w * b.median;
            p95 += w * b.p95;
            p.meanMin = p.targets == 0 ? b.mean : std::min(p.meanMin, b.mean);
            p.meanMax = p.targets == 0 ? b.mean : std::max(p.meanMax, b.mean);
            p.count += b.count;
            ++p.targets;
        }
        if (p.count > 0) {
            const double n = double(p.count);
            p.mean = float(mean / n);
            p.p5 = float(p5 / n);
            p.median = float(median / n);
            p.p95 = float(p95 / n);
        }
        out.buckets.push_back(p);
    }
    return out;
}

std::string PooledCalibration::toMarkdown() const {
    std::string out =
        fmt::format("Calibration of `{}` pooled over {} targets\n\n", encoder, targets.size());
    out +=
        "| what the patch shows | band | mean | p5 | median | p95 | patches | targets "
        "| per-target means | mean in band |\n";
    out += "|---|---|---:|---:|---:|---:|---:|---:|---|---|\n";
    for (const PooledCalibrationBucket& b : buckets) {
        const std::string band = bandText(b.hasBand, b.bandLow, b.bandHigh);
        if (b.count == 0) {
            out += fmt::format("| {} | {} | - | - | - | - | 0 | 0 | - | {} |\n", b.label, band,
                               b.hasBand ? "no data" : "-");
            continue;
        }
        out += fmt::format(
            "| {} | {} | {:.3f} | {:.3f} | {:.3f} | {:.3f} | {} | {} | "
            "{:.3f} - {:.3f} | {} |\n",
            b.label, band, b.mean, b.p5, b.median, b.p95, b.count, b.targets, b.meanMin, b.meanMax,
            b.hasBand ? (b.meanInBand() ? "yes" : "NO") : "-");
    }
    return out;
}

}  // namespace proreff
