#include "app/option_checks.h"

#include <fmt/core.h>

#include <cctype>
#include <cerrno>
#include <cfloat>
#include <climits>
#include <cmath>
#include <cstdlib>
#include <map>

#include "core/errors.h"
#include "core/features/encoder_factory.h"
#include "core/features/encoder_role.h"

namespace proreff::app {
namespace {

/// The whole of `text` as a finite double written in decimal (digits, '.', an exponent; a '-'
/// first), else false: no blanks, hex, inf or nan, which strtod alone would take.
bool finiteNumber(const std::string& text, double& value) {
    if (text.empty() ||
        !(std::isdigit(static_cast<unsigned char>(text[0])) || text[0] == '-' || text[0] == '.'))
        return false;
    for (char c : text)
        if (!std::isdigit(static_cast<unsigned char>(c)) && c != '.' && c != 'e' && c != 'E' &&
            c != '+' && c != '-')
            return false;
    char* end = nullptr;
    errno = 0;
    value = std::strtod(text.c_str(), &end);
    return errno == 0 && end == text.c_str() + text.size() && std::isfinite(value);
}

std::map<const CLI::Option*, CheckedOption>& checkedOptions() {
    static std::map<const CLI::Option*, CheckedOption> options;
    return options;
}

/// "torchscript:PATH" in a list of choices: the prefix "torchscript:" and any text after it.
bool matchesChoice(const std::string& text, const std::string& choice) {
    const std::string placeholder = ":PATH";
    if (choice.size() > placeholder.size() &&
        choice.compare(choice.size() - placeholder.size(), placeholder.size(), placeholder) == 0) {
        const size_t prefix = choice.size() - placeholder.size() + 1;
        return text.size() > prefix && text.compare(0, prefix, choice, 0, prefix) == 0;
    }
    return text == choice;
}

std::string bound(double v) {
    return fmt::format("{:g}", v);
}

std::string realRange(double lo, double hi, bool openLo, bool openHi) {
    return fmt::format("{}{}, {}{}", openLo ? "(" : "[", bound(lo), bound(hi), openHi ? ")" : "]");
}

}  // namespace

const CheckedOption* checkedOption(const CLI::Option* option) {
    const auto it = checkedOptions().find(option);
    return it == checkedOptions().end() ? nullptr : &it->second;
}

void forgetCheckedOptions() {
    checkedOptions().clear();
}

namespace detail {

CLI::Option* remember(CLI::Option* option, CheckedOption checked) {
    checkedOptions()[option] = std::move(checked);
    return option;
}

CLI::Option* rememberInteger(CLI::Option* option, long long lo, unsigned long long hi) {
    CheckedOption c;
    c.kind = CheckedOption::Kind::Integer;
    c.lo = double(lo);
    c.hi = double(hi);
    c.loText = std::to_string(lo);
    c.hiText = std::to_string(hi);
    return remember(option, std::move(c));
}

CLI::Option* rememberReal(CLI::Option* option, double lo, double hi, bool openLo, bool openHi) {
    CheckedOption c;
    c.kind = CheckedOption::Kind::Real;
    c.lo = lo;
    c.hi = hi;
    c.loText = fmt::format("{}", lo);  // the shortest text that reads back as lo
    c.hiText = fmt::format("{}", hi);
    c.openLo = openLo;
    c.openHi = openHi;
    return remember(option, std::move(c));
}

bool integerDigits(const std::string& text, bool negativeAllowed) {
    const size_t first = negativeAllowed && !text.empty() && text[0] == '-' ? 1 : 0;
    if (text.size() <= first) return false;
    for (size_t i = first; i < text.size(); ++i)
        if (text[i] < '0' || text[i] > '9') return false;
    return true;
}

void badRange(const std::string& name, const std::string& why) {
    throw std::logic_error(name + ": declared range " + why);
}

void checkRealRange(const std::string& name, double lo, double hi, bool asFloat) {
    const double most = asFloat ? double(FLT_MAX) : DBL_MAX;
    if (!(std::isfinite(lo) && std::isfinite(hi) && lo < hi && std::abs(lo) <= most &&
          std::abs(hi) <= most))
        badRange(name, realRange(lo, hi, false, false) + " is empty, infinite or beyond its type");
}

CLI::Validator realIn(double lo, double hi, bool openLo, bool openHi, bool asFloat) {
    const std::string range = realRange(lo, hi, openLo, openHi);
    return CLI::Validator(
        [=](std::string& text) -> std::string {
            const auto inside = [&](double v, double a, double b) {
                return (openLo ? v > a : v >= a) && (openHi ? v < b : v <= b);
            };
            double v = 0;
            bool ok = finiteNumber(text, v) && inside(v, lo, hi);
            // A float option holds the float nearest v (1e-50 becomes 0): check that too, against
            // the ends as floats (the range lies within float, so the casts are defined).
            if (ok && asFloat) ok = inside(float(v), float(lo), float(hi));
            return ok ? std::string() : "'" + text + "' is not a number in " + range;
        },
        "in " + range);
}

}  // namespace detail

CLI::Validator oneOf(const std::vector<std::string>& choices) {
    std::string list;
    for (const std::string& c : choices) list += (list.empty() ? "" : ", ") + c;
    return CLI::Validator(
        [=](std::string& text) -> std::string {
            for (const std::string& c : choices)
                if (matchesChoice(text, c)) return {};
            return "'" + text + "' is not one of " + list;
        },
        "one of " + list);
}

CLI::Option* addChoice(CLI::App& cmd, const std::string& name, std::string& var,
                       const std::vector<std::string>& choices, const std::string& help) {
    CheckedOption c;
    c.kind = CheckedOption::Kind::Choice;
    c.choices = choices;
    return detail::remember(cmd.add_option(name, var, help)->check(oneOf(choices)), std::move(c));
}

CLI::Option* addChoice(CLI::App& cmd, const std::string& name, std::vector<std::string>& var,
                       const std::vector<std::string>& choices, const std::string& help) {
    CheckedOption c;
    c.kind = CheckedOption::Kind::Choice;
    c.choices = choices;
    return detail::remember(cmd.add_option(name, var, help)->check(oneOf(choices)), std::move(c));
}

CLI::Option* addBool(CLI::App& cmd, const std::string& name, bool& var, const std::string& help) {
    CheckedOption c;
    c.kind = CheckedOption::Kind::Choice;
    c.choices = {"true", "false", "on", "off", "yes", "no", "1", "0"};
    CLI::Option* o = cmd.add_option(name, var, help)->check(oneOf(c.choices));
    return detail::remember(o, std::move(c));
}

std::vector<std::string> encoderChoices() {
    std::vector<std::string> c = roleChoices();
    for (const std::string& role : encoderRoles())
        for (const std::string& spec : knownEncoderSpecs()) c.push_back(role + "=" + spec);
    return c;
}

std::vector<std::string> featureCloudChoices() {
    return roleChoices();
}

CLI::Option* addCloudChoice(CLI::App& cmd, const std::string& name, std::string& var,
                            const std::string& help) {
    CLI::Option* o = addChoice(cmd, name, var, featureCloudChoices(), help);
    o->transform(CLI::Validator(
        [](std::string& text) {  // (runs before the choice check: unknown text passes on)
            if (!roleOf(text).empty()) text = roleOf(text);
            return std::string();
        },
        ""));
    return o;
}

std::vector<std::string> splitChoices() {
    return {"train", "val", "test"};
}

CLI::Validator finiteIn(double lo, double hi, bool openLo, bool openHi) {
    return detail::realIn(lo, hi, openLo, openHi, false);
}

CLI::Validator finitePositive() {
    return detail::realIn(0, DBL_MAX, true, false, false);
}

CLI::Validator finiteNonNegative() {
    return detail::realIn(0, DBL_MAX, false, false, false);
}

CLI::Validator integerAtLeast(long long least) {
    if (least < 0) return integerIn<long long>(least, LLONG_MAX);
    return integerIn<unsigned long long>(static_cast<unsigned long long>(least), ULLONG_MAX);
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
