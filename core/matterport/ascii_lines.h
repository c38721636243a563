#pragma once
// Line-and-field reading for the whitespace-separated ASCII formats of Matterport3D (.house,
// .conf). Every failure is a DataError reading "<file>: line <n>: <problem>".
#include <string>
#include <string_view>
#include <vector>

namespace proreff {

/// One line split into whitespace-separated fields, with typed accessors that throw DataError
/// naming the file, the line and the field.
class AsciiLine {
  public:
    AsciiLine(const std::string& fileName, int lineNumber, std::vector<std::string_view> fields)
        : file_(fileName), line_(lineNumber), fields_(std::move(fields)) {}

    int lineNumber() const { return line_; }
    size_t size() const { return fields_.size(); }
    std::string_view text(size_t i) const { return fields_.at(i); }

    /// Throws unless the line has exactly `n` fields; `what` names the line's kind.
    void expectFields(size_t n, std::string_view what) const;
    /// A base-10 int (optional leading '-'); throws when not one or out of int range.
    int integer(size_t i, std::string_view what) const;
    /// A finite decimal number; throws for text, NaN and infinities.
    double number(size_t i, std::string_view what) const;
    /// Checks that fields [from, to) are numbers (the formats' ignored "0" fields).
    void numbers(size_t from, size_t to, std::string_view what) const;
    /// An index in [-1, count): -1 is "none".
    int indexBelow(size_t i, int count, std::string_view what) const;

    [[noreturn]] void fail(const std::string& problem) const;

  private:
    std::string file_;
    int line_;
    std::vector<std::string_view> fields_;
};

/// Iterates over the non-blank lines of a text ('\n' or "\r\n" line ends, fields separated by
/// spaces or tabs). Line numbers count every line from 1.
class AsciiLines {
  public:
    AsciiLines(std::string_view text, std::string fileName)
        : text_(text), file_(std::move(fileName)) {}

    /// Advances to the next non-blank line; false at the end of the text.
    bool next();
    const AsciiLine& line() const { return current_; }
    int lineNumber() const { return current_.lineNumber(); }
    const std::string& fileName() const { return file_; }

  private:
    std::string_view text_;
    std::string file_;
    size_t pos_ = 0;
    int number_ = 0;
    AsciiLine current_{"", 0, {}};
};

/// Parses a whole field as an int / a finite double; false when it is not one.
bool parseInt(std::string_view s, int& out);
bool parseFiniteDouble(std::string_view s, double& out);

}  // namespace proreff
