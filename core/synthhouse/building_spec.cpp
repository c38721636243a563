#include "core/synthhouse/building_spec.h"

#include "core/errors.h"

namespace proreff {

void BuildingSpec::validate() const {
    auto fail = [](const std::string& what) {
        throw UsageError("invalid SynthHouse building spec: " + what);
    };
    if (floors < 1 || floors > 4) fail("floors must be 1 to 4, got " + std::to_string(floors));
    if (!(minWidth > 0 && minWidth <= maxWidth)) fail("need 0 < minWidth <= maxWidth");
    if (minWidth < 6.0) fail("minWidth must be at least 6 m");
    if (maxWidth > 40.0) fail("maxWidth must be at most 40 m");
    if (!(minBand >= 2.6 && minBand <= maxBand && maxBand <= 8.0))
        fail("need 2.6 <= minBand <= maxBand <= 8");
    if (!(minHall >= 1.1 && minHall <= maxHall && maxHall <= 3.0))
        fail("need 1.1 <= minHall <= maxHall <= 3");
    if (!(viewpointSpacing >= 1.0 && viewpointSpacing <= 4.0))
        fail("viewpointSpacing must be 1 to 4 m");
    if (!(garageChance >= 0 && garageChance <= 1)) fail("garageChance must be in [0, 1]");
}

}  // namespace proreff
