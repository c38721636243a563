#pragma once
// Reading and writing Matterport3D `.house` files (house_segmentations/<scan>.house, "ASCII 1.1").
//
// The file is a header line `ASCII 1.1`, an `H` line with the counts, then the records in this
// order: L levels, R regions, P portals, S surfaces, V vertices, P panoramas, I images,
// C categories, O objects, E segments. Portals and panoramas share the letter P: the first
// `#portals` P lines (which precede the S and V lines) are portals, the rest panoramas; the two
// also differ in field count (15 and 13). Levels, regions, panoramas, categories and objects are
// kept; the other records are checked (field count, numbers, indices) and skipped.
// A "-" string field is read as "" and "" is written as "-". Category names use '#' for spaces.
#include <filesystem>
#include <string>
#include <string_view>

#include "core/matterport/house.h"

namespace proreff {

/// Reads and validates a .house file. House::name is the file's house name (its `H` line).
/// Throws DataError naming the file, the line and the problem (missing file, unknown line type,
/// wrong field count, non-numeric field, index out of range, records out of order, counts in the
/// H line that disagree with the records).
House readHouseFile(const std::filesystem::path& path);

/// Parses the text of a .house file; `nameForErrors` is the file name DataError reports.
House parseHouse(std::string_view text, const std::string& nameForErrors);

/// The .house text of `house` (no portals, surfaces, vertices, images or segments; the file's
/// own indices are the positions in the vectors). Throws DataError (naming `nameForErrors`) for
/// what the format cannot hold: an index out of range, a non-finite number, whitespace in a
/// name or label, '#' in a category name.
std::string formatHouse(const House& house, const std::string& nameForErrors);

/// Writes formatHouse(house) atomically (temporary file + rename), creating parent folders.
void writeHouseFile(const std::filesystem::path& path, const House& house);

}  // namespace proreff
