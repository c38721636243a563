#include "core/matterport/ascii_lines.h"

#include <fmt/format.h>

#include <charconv>
#include <cmath>

#include "core/errors.h"

namespace proreff {
namespace {

bool isBlank(char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

std::string printable(std::string_view s) {
    constexpr size_t kMax = 40;
    std::string out;
    for (char c : s.substr(0, kMax)) out += (c >= 32 && c < 127) ? c : '?';
    if (s.size() > kMax) out += "...";
    return out;
}

}  // namespace

bool parseInt(std::string_view s, int& out) {
    if (s.empty()) return false;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
    return ec == std::errc() && end == s.data() + s.size();
}

bool parseFiniteDouble(std::string_view s, double& out) {
    if (s.empty()) return false;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
    return ec == std::errc() && end == s.data() + s.size() && std::isfinite(out);
}

void AsciiLine::fail(const std::string& problem) const {
    throw DataError(file_, fmt::format("line {}: {}", line_, problem));
}

void AsciiLine::expectFields(size_t n, std::string_view what) const {
    if (fields_.size() != n)
        fail(fmt::format("{} line has {} fields, expected {}", what, fields_.size(), n));
}

int AsciiLine::integer(size_t i, std::string_view what) const {
    int v = 0;
    if (!parseInt(fields_.at(i), v))
        fail(fmt::format("field {} ({}) is '{}', not an integer", i + 1, what,
                         printable(fields_.at(i))));
    return v;
}

double AsciiLine::number(size_t i, std::string_view what) const {
    double v = 0;
    if (!parseFiniteDouble(fields_.at(i), v))
        fail(fmt::format("field {} ({}) is '{}', not a finite number", i + 1, what,
                         printable(fields_.at(i))));
    return v;
}

void AsciiLine::numbers(size_t from, size_t to, std::string_view what) const {
    for (size_t i = from; i < to; ++i) number(i, what);
}

int AsciiLine::indexBelow(size_t i, int count, std::string_view what) const {
    const int v = integer(i, what);
    if (v < -1 || v >= count)
        fail(fmt::format("{} {} is out of range (-1 or 0..{})", what, v, count - 1));
    return v;
}

bool AsciiLines::next() {
    while (pos_ < text_.size()) {
        const size_t eol = text_.find('\n', pos_);
        const size_t end = eol == std::string_view::npos ? text_.size() : eol;
        const std::string_view raw = text_.substr(pos_, end - pos_);
        pos_ = end + 1;
        ++number_;
        std::vector<std::string_view> fields;
        size_t i = 0;
        while (i < raw.size()) {
            while (i < raw.size() && isBlank(raw[i])) ++i;
            const size_t start = i;
            while (i < raw.size() && !isBlank(raw[i])) ++i;
            if (i > start) fields.push_back(raw.substr(start, i - start));
        }
        if (fields.empty()) continue;
        current_ = AsciiLine(file_, number_, std::move(fields));
        return true;
    }
    return false;
}

}  // namespace proreff
