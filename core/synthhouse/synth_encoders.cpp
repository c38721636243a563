#include "core/synthhouse/synth_encoders.h"

#include "core/features/encoder_factory.h"
#include "core/synthhouse/catalogue.h"

namespace proreff {

std::unique_ptr<Encoder> createWorldEncoder(const std::string& spec, int grid) {
    EncoderOptions options;
    options.gridRows = options.gridCols = grid;
    if (spec.rfind("synth-", 0) == 0) {
        for (const auto& [category, rooms] : synthCatalogue().categoryRoomPrior()) {
            auto& out = options.categoryRooms[category];
            for (const auto& [room, weight] : rooms)
                out.emplace_back(room, static_cast<float>(weight));
        }
    }
    return createEncoder(spec, options);
}

}  // namespace proreff
