#include "core/viz/value_range.h"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>

#include "core/errors.h"

namespace proreff {

namespace {

void requireMask(const std::vector<float>& values, const std::vector<uint8_t>& mask) {
    if (!mask.empty() && mask.size() != values.size())
        throw UsageError(
            fmt::format("a mask of {} entries for {} values", mask.size(), values.size()));
}

bool counted(const std::vector<float>& v, const std::vector<uint8_t>& mask, size_t i) {
    return std::isfinite(v[i]) && (mask.empty() || mask[i]);
}

}  // namespace

const char* rangeFitName(RangeFit fit) {
    switch (fit) {
        case RangeFit::Auto:
            return "auto";
        case RangeFit::Percentile:
            return "percentile";
        case RangeFit::Manual:
            return "manual";
    }
    return "?";
}

std::optional<RangeFit> parseRangeFit(const std::string& name) {
    for (RangeFit f : {RangeFit::Auto, RangeFit::Percentile, RangeFit::Manual})
        if (name == rangeFitName(f)) return f;
    return std::nullopt;
}

std::optional<ValueRange> fitValueRange(const std::vector<float>& values,
                                        const std::vector<uint8_t>& mask, RangeFit fit,
                                        float lowPercent, float highPercent) {
    requireMask(values, mask);
    if (!(lowPercent >= 0.f && lowPercent < highPercent && highPercent <= 100.f))
        throw UsageError(fmt::format("percentiles need 0 <= LOW < HIGH <= 100, got {} {}",
                                     lowPercent, highPercent));
    if (fit == RangeFit::Manual) return std::nullopt;
    ValueRange r{INFINITY, -INFINITY};
    if (fit == RangeFit::Auto) {
        for (size_t i = 0; i < values.size(); ++i)
            if (counted(values, mask, i))
                r.lo = std::min(r.lo, values[i]), r.hi = std::max(r.hi, values[i]);
        if (r.lo > r.hi) return std::nullopt;
    } else {
        std::vector<float> finite;
        finite.reserve(values.size());
        for (size_t i = 0; i < values.size(); ++i)
            if (counted(values, mask, i)) finite.push_back(values[i]);
        if (finite.empty()) return std::nullopt;
        auto rank = [&](float percent) {
            const size_t k =
                size_t(std::lround(double(percent) / 100.0 * double(finite.size() - 1)));
            std::nth_element(finite.begin(), finite.begin() + long(k), finite.end());
            return finite[k];
        };
        r.lo = rank(lowPercent);
        r.hi = rank(highPercent);
    }
    if (!(r.hi > r.lo)) r.hi = r.lo + 1e-3f;
    return r;
}

std::vector<uint32_t> valueHistogram(const std::vector<float>& values,
                                     const std::vector<uint8_t>& mask, float lo, float hi,
                                     int bins) {
    requireMask(values, mask);
    if (bins < 1) throw UsageError(fmt::format("a histogram needs bins >= 1, got {}", bins));
    if (lo == hi || !std::isfinite(lo) || !std::isfinite(hi))
        throw UsageError(
            fmt::format("a histogram needs a finite range LO != HI, got {} {}", lo, hi));
    const float a = std::min(lo, hi), b = std::max(lo, hi);
    std::vector<uint32_t> out(size_t(bins), 0);
    for (size_t i = 0; i < values.size(); ++i) {
        if (!counted(values, mask, i)) continue;
        const double t = (double(values[i]) - a) / (double(b) - a);
        ++out[size_t(std::clamp(long(std::floor(t * bins)), 0L, long(bins - 1)))];
    }
    return out;
}

}  // namespace proreff
