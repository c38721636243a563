#pragma once
// Append-only JSON Lines files that survive a kill: every line written and fsynced before the
// call returns; on reading, a bad LAST line (a write cut short) is reported so the caller can cut
// it and resume, while a bad line before the last is an error, never skipped with good data after.
#include <cstddef>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

namespace proreff {

struct JsonLinesRead {
    size_t goodBytes = 0;         ///< bytes up to and including the last good line
    bool badLastLine = false;     ///< the last non-blank line could not be parsed
    std::string lastLineProblem;  ///< "line N: why", when badLastLine
    size_t blankLines = 0;        ///< blank lines skipped (before the last good line or after)
};

/// Calls parse(line, lineNumber) for every non-blank line of `file` (1-based numbers); parse
/// throws std::exception for a bad line. A missing file reads as empty. Throws DataError naming
/// the file and the line for a bad line that is not the last.
JsonLinesRead readJsonLines(const std::filesystem::path& file,
                            const std::function<void(std::string_view, size_t)>& parse);

/// Truncates `file` to `goodBytes` (cutting a bad last line off). Throws DataError naming the
/// file.
void cutBadLastLine(const std::filesystem::path& file, size_t goodBytes);

/// Appends lines to a file opened O_APPEND (created with its folder if missing); a last line
/// left without its newline is ended first. Not thread-safe.
class DurableLineWriter {
  public:
    /// Throws DataError naming the file when it cannot be opened.
    explicit DurableLineWriter(const std::filesystem::path& file);
    ~DurableLineWriter();
    DurableLineWriter(const DurableLineWriter&) = delete;
    DurableLineWriter& operator=(const DurableLineWriter&) = delete;

    /// Writes `line` + '\n' and fsyncs. Throws DataError naming the file on failure.
    void append(std::string_view line);
    const std::filesystem::path& path() const { return path_; }

  private:
    void writeAll(std::string_view bytes);
    std::filesystem::path path_;
    int fd_ = -1;
};

/// j[key]; throws std::invalid_argument "missing \"key\"".
const nlohmann::json& jsonField(const nlohmann::json& j, const char* key);
/// j[key] as a string; throws std::invalid_argument when missing or not a string.
std::string jsonText(const nlohmann::json& j, const char* key);

}  // namespace proreff
