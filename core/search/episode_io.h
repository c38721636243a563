#pragma once
// Episode files: JSON Lines, one episode a line (episode.h), appended one line per finished
// episode, flushed and fsynced, so a killed run loses no finished episode; reading tells a
// partial or corrupt last line (the interrupted write, re-run on resume) from a corrupt line in
// the middle (an error).
#include <cstdint>
#include <filesystem>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

#include "core/io/json_lines.h"
#include "core/search/episode.h"

namespace proreff {

/// One JSON line, without the newline. Non-finite numbers are written as null. Every wall-clock
/// figure sits under the one key "timing" ({"decision_ms": [per decision]}), so two runs with
/// the same seed write identical lines once that key is dropped (a human episode's "human" also
/// holds wall-clock seconds: a participant's episode is not re-run).
std::string formatEpisode(const Episode& episode);

/// Parses one line. Throws std::invalid_argument saying what is wrong. Required keys: agent, scan,
/// start, target, goals, path, path_length, steps, success, spl, multi_floor; "challenge" defaults
/// to "<scan>/<start>/<target>", "shortest" to NaN (null = unreachable: +inf), "tau" to 0.3.
Episode parseEpisode(std::string_view line);

struct EpisodeFile {
    std::vector<Episode> episodes;
    bool badLastLine = false;     ///< the last line is partial or corrupt (not in `episodes`)
    std::string lastLineProblem;  ///< why, when badLastLine
    uint64_t goodBytes = 0;       ///< bytes up to the end of the last good line
    size_t blankLines = 0;        ///< blank lines skipped
};

/// Reads an episode file (a missing file reads as empty). `withDecisions` false drops each
/// episode's decisions after parsing (saves memory); `withCells` false keeps the decisions but
/// drops each one's DecisionInfo::cells (most of a line's bytes). Throws DataError naming the
/// file and the line for a corrupt line that is not the last one.
EpisodeFile readEpisodeFile(const std::filesystem::path& file, bool withDecisions = true,
                            bool withCells = true);

/// The episode files of a run folder (episodes*.jsonl, sorted: its shards) or `run` itself when it
/// is a file. Throws UsageError when it does not exist or holds no episode file.
std::vector<std::filesystem::path> runEpisodeFiles(const std::filesystem::path& run);

/// readEpisodeFile(), then cuts a bad last line off the file (so appending resumes cleanly).
EpisodeFile resumeEpisodeFile(const std::filesystem::path& file, bool withDecisions = true);

/// Appends episodes to a file (created with its folder if missing), one line each, flushed and
/// fsynced before append() returns. Thread-safe. Throws DataError naming the file on I/O failure.
class EpisodeLog {
  public:
    explicit EpisodeLog(const std::filesystem::path& file);

    void append(const Episode& episode);
    const std::filesystem::path& path() const { return writer_.path(); }

  private:
    DurableLineWriter writer_;
    std::mutex mutex_;
};

}  // namespace proreff
