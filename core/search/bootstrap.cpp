#include "core/search/bootstrap.h"

#include <algorithm>
#include <cmath>

#include "core/util/rng.h"

namespace proreff {

Interval bootstrapMean(const std::vector<double>& values, uint64_t seed, int resamples,
                       double level) {
    if (values.empty() || resamples < 1) return {};
    Rng rng(seed);
    const int n = int(values.size());
    std::vector<double> means(static_cast<size_t>(resamples));
    for (double& m : means) {
        double sum = 0;
        for (int i = 0; i < n; ++i) sum += values[size_t(rng.uniformInt(0, n - 1))];
        m = sum / n;
    }
    return percentileInterval(std::move(means), level);
}

Interval percentileInterval(std::vector<double> statistics, double level) {
    Interval out;
    std::erase_if(statistics, [](double v) { return !std::isfinite(v); });
    if (statistics.empty()) return out;
    std::sort(statistics.begin(), statistics.end());
    const double tail = (1.0 - level) / 2.0;
    const long last = long(statistics.size()) - 1;
    const auto at = [&](double q) {
        return statistics[size_t(std::clamp(std::lround(q * double(last)), 0L, last))];
    };
    out.lo = at(tail);
    out.hi = at(1.0 - tail);
    return out;
}

}  // namespace proreff
