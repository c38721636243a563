#pragma once
// The verbs' options, declared from one table-driven API: addInt / addReal / addChoice (addSeed,
// addBool) register a CLI11 option with a validator that checks the text before CLI11 converts
// it, so a bad value fails while parsing (before anything is written) with a message naming the
// option and what it accepts, and runCli exits 1. Integers are digits only and never wrap or
// saturate; reals are decimal, finite and in range; names are checked against their list. Each
// declared option is remembered (checkedOption) so that tests/cli can walk every verb's options
// and try bad values.
#include <CLI/CLI.hpp>
#include <charconv>
#include <concepts>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace proreff::app {

/// How an option was declared by addInt / addReal / addChoice (tests/cli's walk reads it back).
struct CheckedOption {
    enum class Kind { Integer, Real, Choice };
    Kind kind = Kind::Integer;
    double lo = 0, hi = 0;                ///< Integer, Real: the range (wide integer ends rounded)
    std::string loText, hiText;           ///< Integer, Real: the ends exactly, as text
    bool openLo = false, openHi = false;  ///< Real: that end is excluded
    std::vector<std::string> choices;     ///< Choice: the names ("X:PATH": "X:" then any text)
};

/// How `option` was declared by addInt / addReal / addChoice; nullptr for any other option.
const CheckedOption* checkedOption(const CLI::Option* option);

/// Forgets every declared option; called before a new root app is built (a freed option's
/// address may come back as an option that was not declared here).
void forgetCheckedOptions();

namespace detail {
CLI::Option* remember(CLI::Option* option, CheckedOption checked);
CLI::Option* rememberInteger(CLI::Option* option, long long lo, unsigned long long hi);
CLI::Option* rememberReal(CLI::Option* option, double lo, double hi, bool openLo, bool openHi);
/// Digits only, '-' first when `negativeAllowed`; false for empty text.
bool integerDigits(const std::string& text, bool negativeAllowed);
/// Throws std::logic_error naming the option: a declaration whose range is empty, infinite or
/// beyond the option's C++ type is a bug of the verb.
[[noreturn]] void badRange(const std::string& name, const std::string& why);
/// badRange unless lo < hi, both finite (and within float when `asFloat`).
void checkRealRange(const std::string& name, double lo, double hi, bool asFloat);
CLI::Validator realIn(double lo, double hi, bool openLo, bool openHi, bool asFloat);
}  // namespace detail

template <class T>
concept CheckedInteger = std::integral<T> && !std::same_as<T, bool>;

/// Integer text in [lo, hi]: digits only (a '-' first only when lo < 0), converted to T with
/// std::from_chars (a value beyond T is refused, never wrapped or saturated), then range-checked.
/// Accepted text is rewritten in plain decimal (CLI11 would read "010" as octal).
template <CheckedInteger T>
CLI::Validator integerIn(T lo, T hi) {
    const std::string range = "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
    return CLI::Validator(
        [=](std::string& text) -> std::string {
            T v{};
            if (detail::integerDigits(text, std::cmp_less(lo, 0))) {
                const char* end = text.data() + text.size();
                const auto [stop, ec] = std::from_chars(text.data(), end, v);
                if (ec == std::errc() && stop == end && v >= lo && v <= hi) {
                    text = std::to_string(v);
                    return {};
                }
            }
            return "'" + text + "' is not an integer in " + range;
        },
        "in " + range);
}

/// Decimal text (no hex, inf, nan or blanks) whose value is finite as T and in the range (an end
/// is excluded when its flag says so).
template <std::floating_point T>
CLI::Validator realIn(double lo, double hi, bool openLo = false, bool openHi = false) {
    return detail::realIn(lo, hi, openLo, openHi, std::same_as<T, float>);
}

/// Name text that is one of `choices`; "X:PATH" in the list accepts "X:" followed by any text
/// (torchscript:model.pt). The message lists the choices.
CLI::Validator oneOf(const std::vector<std::string>& choices);

namespace detail {
template <CheckedInteger T, class Var>
CLI::Option* addInteger(CLI::App& cmd, const std::string& name, Var& var, long long lo,
                        unsigned long long hi, const std::string& help) {
    if (!std::in_range<T>(lo) || !std::in_range<T>(hi) || std::cmp_greater(lo, hi))
        badRange(name, "[" + std::to_string(lo) + ", " + std::to_string(hi) +
                           "] is empty or does not fit its type");
    CLI::Option* o = cmd.add_option(name, var, help)->check(integerIn<T>(T(lo), T(hi)));
    return rememberInteger(o, lo, hi);
}
template <std::floating_point T, class Var>
CLI::Option* addReal(CLI::App& cmd, const std::string& name, Var& var, double lo, double hi,
                     bool openLo, bool openHi, const std::string& help) {
    checkRealRange(name, lo, hi, std::same_as<T, float>);
    CLI::Option* o = cmd.add_option(name, var, help)
                         ->check(realIn(lo, hi, openLo, openHi, std::same_as<T, float>));
    return rememberReal(o, lo, hi, openLo, openHi);
}
}  // namespace detail

/// Adds the integer option `name` bound to `var` (with a std::vector, each value of each
/// occurrence, or of each delimited element, checked), accepting integerIn(lo, hi). Throws
/// std::logic_error when [lo, hi] is empty or does not fit T.
template <CheckedInteger T>
CLI::Option* addInt(CLI::App& cmd, const std::string& name, T& var, long long lo,
                    unsigned long long hi, const std::string& help) {
    return detail::addInteger<T>(cmd, name, var, lo, hi, help);
}
template <CheckedInteger T>
CLI::Option* addInt(CLI::App& cmd, const std::string& name, std::vector<T>& var, long long lo,
                    unsigned long long hi, const std::string& help) {
    return detail::addInteger<T>(cmd, name, var, lo, hi, help);
}

/// Upper ends the verbs share: worker threads, and counts of things (points, images, steps ...).
inline constexpr unsigned long long kMaxThreads = 4096;
inline constexpr unsigned long long kMaxCount = 100000000;

/// addInt over the whole non-negative range of T: a seed (2^64 - 1 for a uint64_t).
template <CheckedInteger T>
CLI::Option* addSeed(CLI::App& cmd, const std::string& name, T& var, const std::string& help) {
    return addInt(cmd, name, var, 0, std::numeric_limits<T>::max(), help);
}
template <CheckedInteger T>
CLI::Option* addSeed(CLI::App& cmd, const std::string& name, std::vector<T>& var,
                     const std::string& help) {
    return addInt(cmd, name, var, 0, std::numeric_limits<T>::max(), help);
}

/// Adds the real option `name` bound to `var` (or each element of a std::vector), accepting
/// realIn(lo, hi, openLo, openHi). Throws std::logic_error for an empty or infinite range, or
/// one beyond T.
template <std::floating_point T>
CLI::Option* addReal(CLI::App& cmd, const std::string& name, T& var, double lo, double hi,
                     bool openLo, bool openHi, const std::string& help) {
    return detail::addReal<T>(cmd, name, var, lo, hi, openLo, openHi, help);
}
template <std::floating_point T>
CLI::Option* addReal(CLI::App& cmd, const std::string& name, std::vector<T>& var, double lo,
                     double hi, bool openLo, bool openHi, const std::string& help) {
    return detail::addReal<T>(cmd, name, var, lo, hi, openLo, openHi, help);
}

/// Adds the option `name` bound to `var` (or each element of a std::vector), accepting only
/// oneOf(choices).
CLI::Option* addChoice(CLI::App& cmd, const std::string& name, std::string& var,
                       const std::vector<std::string>& choices, const std::string& help);
CLI::Option* addChoice(CLI::App& cmd, const std::string& name, std::vector<std::string>& var,
                       const std::vector<std::string>& choices, const std::string& help);

/// Adds the option `name` taking a value for the bool `var`: true, false, on, off, yes, no, 1
/// or 0 (oneOf those; CLI11 alone would also read "" as false).
CLI::Option* addBool(CLI::App& cmd, const std::string& name, bool& var, const std::string& help);

/// What extract's --encoder accepts: a role or stand-in (dino, clip, synth-dino, synth-clip) and
/// ROLE=SPEC for every role and spec (dino=torchscript:PATH ...).
std::vector<std::string> encoderChoices();
/// Stored feature clouds by role (core/features/encoder_role.h): dino, clip, and the stand-ins'
/// names for their roles.
std::vector<std::string> featureCloudChoices();
/// Adds `name` choosing a stored cloud (featureCloudChoices); the value is stored as its role.
CLI::Option* addCloudChoice(CLI::App& cmd, const std::string& name, std::string& var,
                            const std::string& help);
/// Splits of a data folder: train, val, test.
std::vector<std::string> splitChoices();

// The validators the verbs used before the table API, now on the same parsers. An option
// checked only by one of these is not declared (checkedOption), so tests/cli fails it: prefer
// addInt / addReal.

/// A finite number in [lo, hi] (an end is open when its flag says so), e.g.
/// finiteIn(0, 1, true, true) for tau in (0, 1).
CLI::Validator finiteIn(double lo, double hi, bool openLo = false, bool openHi = false);

/// A finite number > 0.
CLI::Validator finitePositive();

/// A finite number >= 0.
CLI::Validator finiteNonNegative();

/// An integer >= `least` (integerIn): up to 2^64 - 1 (seeds), or 2^63 - 1 when least < 0.
CLI::Validator integerAtLeast(long long least);

/// Throws UsageError "--NAME: ..." unless `values` is strictly ascending (and not empty).
void requireAscending(const std::string& option, const std::vector<double>& values);

/// Throws UsageError "--NAME (V) must be at least --OTHER (W) ..." when value < least.
void requireAtLeastOption(const std::string& option, long long value, const std::string& other,
                          long long least, const std::string& why);

}  // namespace proreff::app
