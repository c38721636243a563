#pragma once
// Which challenge file a set of episodes was played on, so `report` never merges runs of
// different challenge files: a `search` run folder records it in its run.json
// ("challenges_hash"), a `human-export` output in "<EPISODES>.run.json" beside it.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace proreff::app {

/// 16 hex digits over a challenge file's bytes.
std::string challengeHash(std::string_view fileBytes);

/// What a run read from its data folder, for run.json: {"world": 16 hex digits over scans.txt,
/// the world manifest when present and the connectivity file of each scan, "clouds": {"<scan>/
/// <encoder>": cloudFingerprint}, "encoders": {"<role>": {"encoder", "fingerprint", "dim"}} (of the
/// first scan's cloud: what filled each role)} for the given scans and encoders. A resume on a data
/// folder with any difference is refused. Throws DataError naming a missing cloud's meta.json.
nlohmann::json dataFingerprints(const std::filesystem::path& data,
                                const std::vector<std::string>& scans,
                                const std::vector<std::string>& encoders);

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
