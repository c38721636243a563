#pragma once
// How the benchmark's tables print a rate, a difference and an interval (fractions in, percent
// points out), shared by Table I, the many-world pool and the protocol table.
#include <string>

#include "core/search/bootstrap.h"

namespace proreff {

/// "12.3" for 0.123; "-" for NaN.
std::string percent(double fraction);
/// A difference in points with its sign ("+12.5" for 0.125); "-" for NaN.
std::string signedPoints(double fraction);
/// "[lo, hi]" in percent; "-" for an interval with NaN bounds.
std::string interval(const Interval& i);

}  // namespace proreff
