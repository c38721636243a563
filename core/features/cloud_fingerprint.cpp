#include "core/features/cloud_fingerprint.h"

#include <fmt/format.h>

#include "core/errors.h"
#include "core/features/feature_store.h"
#include "core/features/synth_random.h"
#include "core/io/file_bytes.h"

namespace proreff {
namespace fs = std::filesystem;

std::string cloudFingerprint(const fs::path& where) {
    const fs::path old = where.string() + ".old";
    std::error_code ec;
    const fs::path dir = !fs::exists(where, ec) && fs::exists(old / "meta.json", ec) ? old : where;
    const FeatureMeta m = readFeatureMeta(dir / "meta.json");
    return fmt::format("{} E={} grid {}x{} {} points meta {:016x}", m.encoder, m.dim, m.gridRows,
                       m.gridCols, m.points, synth::hashString(readFileBytes(dir / "meta.json")));
}

std::string cloudsFingerprint(const fs::path& data, const std::vector<std::string>& scans,
                              const std::string& encoder) {
    uint64_t h = synth::hashString(encoder);
    for (const std::string& scan : scans)
        h = synth::hashString(
            scan + ": " + cloudFingerprint(featureDir(data, scan, encoder)) + "\n", h);
    return fmt::format("{:016x}", h);
}

}  // namespace proreff
