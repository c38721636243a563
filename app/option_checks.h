#pragma once
// Validators for the verbs' options, run by CLI11 while parsing (before anything is written): a
// bad value fails with a message naming the option and the allowed range, and main() exits 1.
// Unlike CLI::Range they refuse NaN and infinity, and unlike an unsigned conversion they refuse a
// negative count instead of wrapping it.
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace proreff::app {

/// A finite number in [lo, hi] (an end is open when its flag says so), e.g.
/// finiteIn(0, 1, true, true) for tau in (0, 1).
CLI::Validator finiteIn(double lo, double hi, bool openLo = false, bool openHi = false);

/// A finite number > 0.
CLI::Validator finitePositive();

/// A finite number >= 0.
CLI::Validator finiteNonNegative();

/// An integer >= `least`: digits only, '-' allowed first (then refused unless least allows
/// it); non-negative values up to 2^64 - 1 (seeds).
CLI::Validator integerAtLeast(long long least);

/// Throws UsageError "--NAME: ..." unless `values` is strictly ascending (and not empty).
void requireAscending(const std::string& option, const std::vector<double>& values);

/// Throws UsageError "--NAME (V) must be at least --OTHER (W) ..." when value < least.
void requireAtLeastOption(const std::string& option, long long value, const std::string& other,
                          long long least, const std::string& why);

}  // namespace proreff::app
