#include "core/synthhouse/synth_encoders.h"

#include "core/features/encoder_factory.h"
#include "core/features/language_prior.h"
#include "core/synthhouse/catalogue.h"
#include "core/synthhouse/world_manifest.h"

namespace proreff {

std::unique_ptr<Encoder> createWorldEncoder(const std::string& spec, int grid,
                                            const SynthEncoderKnobs& knobs) {
    EncoderOptions options;
    options.gridRows = options.gridCols = grid;
    if (spec.rfind("synth-", 0) == 0) {
        for (const auto& [category, rooms] : languagePrior()) {
            auto& out = options.categoryRooms[category];
            for (const auto& [room, weight] : rooms)
                out.emplace_back(room, static_cast<float>(weight));
        }
        options.knobs = knobs;
        options.distractorCategories = synthCatalogue().targetCategories();
    }
    return createEncoder(spec, options);
}

SynthEncoderKnobs worldEncoderKnobs(const std::filesystem::path& data) {
    const auto manifest = readWorldManifest(data);
    return manifest ? manifest->encoder : SynthEncoderKnobs{};
}

}  // namespace proreff
