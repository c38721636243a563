#pragma once
// What kind of building generateBuilding makes, and the presets' plans.
#include <cstdint>
#include <string>

namespace proreff {

struct BuildingSpec {
    int floors = 1;                          ///< 1..4
    double minWidth = 9.0, maxWidth = 12.0;  ///< footprint length along x, metres
    double minBand = 3.2, maxBand = 4.6;     ///< depth of the two room bands beside the hallway
    double minHall = 1.3, maxHall = 1.6;     ///< hallway width
    double viewpointSpacing = 2.0;           ///< target distance between neighbouring viewpoints
    double garageChance = 0.25;              ///< chance of a garage on the ground floor

    /// Throws UsageError when a field is out of range (floors outside 1..4, min > max ...).
    void validate() const;
};

struct BuildingPlan {
    BuildingSpec spec;
    uint64_t seed = 0;
    std::string split;  ///< "train" | "val" | "test"
};

}  // namespace proreff
