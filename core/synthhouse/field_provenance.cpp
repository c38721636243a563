#include "core/synthhouse/field_provenance.h"

#include "core/synthhouse/world_fingerprint.h"
#include "core/synthhouse/world_manifest.h"

namespace proreff {

void stampFieldProvenance(FieldFileInfo& info, const std::filesystem::path& data) {
    info.world.clear();
    info.worldFingerprint.clear();
    info.encoderFingerprint.clear();
    const auto manifest = readWorldManifest(data);
    if (!manifest) return;
    info.world = manifest->name();
    info.worldFingerprint = worldFingerprint(manifest->preset, manifest->seed);
    if (!info.encoder.empty())
        info.encoderFingerprint = encoderFingerprint(info.encoder, manifest->encoder);
}

std::string fieldProvenanceMismatch(const FieldFileInfo& info, const std::filesystem::path& data) {
    const auto manifest = readWorldManifest(data);
    if (!manifest) return {};
    if (info.world.empty()) return "the field does not say which world it was trained on";
    if (info.world != manifest->name())
        return "the field was trained on " + info.world + " but the data is " + manifest->name();
    if (info.worldFingerprint != worldFingerprint(manifest->preset, manifest->seed))
        return "the generator now builds " + info.world +
               " differently from the world the field was trained on";
    if (info.encoder.empty() ||
        info.encoderFingerprint != encoderFingerprint(info.encoder, manifest->encoder))
        return "the encoder " + info.encoder +
               " now embeds differently from when the field was trained (or the world's encoder "
               "knobs differ: " +
               encoderKnobsJson(manifest->encoder) + ")";
    return {};
}

}  // namespace proreff
