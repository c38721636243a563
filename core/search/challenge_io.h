#pragma once
// Challenge files (the JSON of challenge.h).
#include <filesystem>
#include <string>
#include <string_view>

#include "core/search/challenge.h"

namespace proreff {

/// Parses a challenge file's text. Throws DataError(nameForErrors, ...) on bad JSON, a wrong
/// "format" / "version", or a malformed entry ("challenge <i> (<id>): <problem>": a missing or
/// empty string, no goals, goal_floors not one per goal, a repeated id), or no challenge at all.
ChallengeSet parseChallenges(std::string_view json, const std::string& nameForErrors);

/// Reads and parses a challenge file. Throws DataError naming the file.
ChallengeSet readChallenges(const std::filesystem::path& file);

std::string formatChallenges(const ChallengeSet& set);

/// Writes formatChallenges() atomically. Throws DataError naming the file on I/O failure.
void writeChallenges(const std::filesystem::path& file, const ChallengeSet& set);

}  // namespace proreff
