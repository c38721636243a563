#include "app/option_checks.h"

#include <fmt/core.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "core/errors.h"

namespace proreff::app {
namespace {

/// The whole of `text` as a finite double, else false.
bool finiteNumber(const std::string& text, double& value) {
    if (text.empty()) return false;
    char* end = nullptr;
    errno = 0;
    value = std::strtod(text.c_str(), &end);
    return errno == 0 && end == text.c_str() + text.size() && std::isfinite(value);
}

std::string bound(double v) {
    return fmt::format("{:g}", v);
}

/// A finite number for which `ok` holds; the message says "'TEXT' is not <what>".
template <class Ok>
CLI::Validator finiteNumberCheck(Ok ok, const std::string& what, const std::string& description) {
    return CLI::Validator(
        [=](std::string& text) -> std::string {
            double v = 0;
            return finiteNumber(text, v) && ok(v) ? std::string() : "'" + text + "' is not " + what;
        },
        description);
}

}  // namespace

CLI::Validator finiteIn(double lo, double hi, bool openLo, bool openHi) {
    const std::string range =
        fmt::format("{}{}, {}{}", openLo ? "(" : "[", bound(lo), bound(hi), openHi ? ")" : "]");
    return finiteNumberCheck(
        [=](double v) { return (openLo ? v > lo : v >= lo) && (openHi ? v < hi : v <= hi); },
        "a number in " + range, "in " + range);
}

CLI::Validator finitePositive() {
    return finiteNumberCheck([](double v) { return v > 0; }, "a finite number > 0", "> 0");
}

CLI::Validator finiteNonNegative() {
    return finiteNumberCheck([](double v) { return v >= 0; }, "a finite number >= 0", ">= 0");
}

CLI::Validator integerAtLeast(long long least) {
    return CLI::Validator(
        [=](std::string& text) -> std::string {
            // Digits only (a '-' first), so no sign, space or fraction slips through strtoll.
            const bool negative = !text.empty() && text[0] == '-';
            const size_t first = negative ? 1 : 0;
            bool ok = text.size() > first;
            for (size_t i = first; i < text.size(); ++i)
                ok = ok && text[i] >= '0' && text[i] <= '9';
            errno = 0;
            if (ok && negative) {
                const long long v = std::strtoll(text.c_str(), nullptr, 10);
                ok = errno == 0 && v >= least;
            } else if (ok) {  // up to 2^64 - 1: seeds are unsigned
                const unsigned long long v = std::strtoull(text.c_str(), nullptr, 10);
                ok = errno == 0 && (least <= 0 || v >= static_cast<unsigned long long>(least));
            }
            return ok ? std::string() : fmt::format("'{}' is not an integer >= {}", text, least);
        },
        fmt::format("integer >= {}", least));
}

void requireAscending(const std::string& option, const std::vector<double>& values) {
    if (values.empty()) throw UsageError(option + ": needs at least one value");
    for (size_t i = 1; i < values.size(); ++i)
        if (!(values[i] > values[i - 1]))
            throw UsageError(fmt::format("{}: values must be strictly ascending ({:g} after {:g})",
                                         option, values[i], values[i - 1]));
}

void requireAtLeastOption(const std::string& option, long long value, const std::string& other,
                          long long least, const std::string& why) {
    if (value < least)
        throw UsageError(
            fmt::format("{} ({}) must be at least {} ({}): {}", option, value, other, least, why));
}

}  // namespace proreff::app
