#pragma once
// A field must have been trained on the data's world and encoder (the fingerprints of its
// metadata), or the user allows a foreign one and gets a loud warning: search, eval-field,
// export-cloud and the studio all check this way.
#include <filesystem>
#include <string>

#include "core/field/field_io.h"

namespace proreff::app {

/// Nothing when `field` fits `data`. Otherwise throws UsageError naming both and what differs
/// ("--allow-foreign-field runs it anyway"), or with `allowForeign` prints a WARNING to stderr.
void checkFieldFits(const FieldFileInfo& field, const std::filesystem::path& file,
                    const std::filesystem::path& data, bool allowForeign);

}  // namespace proreff::app
