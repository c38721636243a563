#include "core/world/building.h"

#include "core/matterport/house_file.h"
#include "core/matterport/images.h"
#include "core/world/connectivity.h"
#include "core/world/data_folder.h"
#include "core/world/floors.h"

namespace proreff {

Building loadBuilding(const std::filesystem::path& root, const std::string& scan) {
    requireScan(openDataFolder(root), scan);
    Building b;
    b.viewpoints = readConnectivity(connectivityPath(root, scan));
    const std::filesystem::path houseFile = houseFilePath(root, scan);
    b.hasHouse = std::filesystem::exists(houseFile);
    if (b.hasHouse) b.house = readHouseFile(houseFile);
    b.floors = floorsFromHouse(b.viewpoints, b.house);  // inferFloors when it has no levels
    return b;
}

}  // namespace proreff
