#include "app/field_fit.h"

#include <fmt/core.h>

#include "core/errors.h"
#include "core/synthhouse/field_provenance.h"

namespace proreff::app {

void checkFieldFits(const FieldFileInfo& field, const std::filesystem::path& file,
                    const std::filesystem::path& data, bool allowForeign) {
    const std::string mismatch = fieldProvenanceMismatch(field, data);
    if (mismatch.empty()) return;
    if (!allowForeign)
        throw UsageError(file.string() + " does not fit " + data.string() + ": " + mismatch +
                         " (--allow-foreign-field runs it anyway)");
    fmt::print(stderr,
               "WARNING: {} does not fit {}: {}. Running it anyway (--allow-foreign-field): the "
               "results measure a field of another world.\n",
               file.string(), data.string(), mismatch);
}

}  // namespace proreff::app
