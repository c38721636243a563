#pragma once
// Which challenge file a set of episodes was played on, so `report` never merges runs of
// different challenge files: a `search` run folder records it in its run.json
// ("challenges_hash"), a `human-export` output in "<EPISODES>.run.json" beside it.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace proreff::app {

/// 16 hex digits over a challenge file's bytes.
std::string challengeHash(std::string_view fileBytes);

/// "<episodes file>.run.json": the sidecar a human export writes.
std::filesystem::path exportRunFile(const std::filesystem::path& episodes);

struct RecordedHash {
    std::filesystem::path file;  ///< the run.json that records it
    std::string hash;
};

/// The challenge-file hashes recorded for episode files: each file's sidecar, else its folder's
/// run.json; files with neither (runs written before the hash existed) are left out. Throws
/// DataError naming a run.json that is not valid JSON.
std::vector<RecordedHash> recordedChallengeHashes(
    const std::vector<std::filesystem::path>& episodeFiles);

}  // namespace proreff::app
