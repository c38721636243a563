#pragma once
// One scan of a data folder as every consumer reads it first (the studio's SceneData, the
// search's SearchWorld): its viewpoints from the connectivity file, its .house when present, and
// the floor of each viewpoint (the house's levels, else inferred from the viewpoints' heights).
#include <filesystem>
#include <string>
#include <vector>

#include "core/matterport/house.h"
#include "core/world/viewpoint.h"

namespace proreff {

struct Building {
    std::vector<Viewpoint> viewpoints;  ///< connectivity file order
    House house;                        ///< empty when the scan has no .house
    bool hasHouse = false;
    std::vector<int> floors;  ///< per viewpoint, 0 = lowest (floorsFromHouse / inferFloors)
};

/// Reads `scan` of the data folder `root`. Throws UsageError for a scan the folder does not
/// list, DataError naming the file for a missing or malformed connectivity or .house file.
Building loadBuilding(const std::filesystem::path& root, const std::string& scan);

}  // namespace proreff
