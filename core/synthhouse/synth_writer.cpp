#include "core/synthhouse/synth_writer.h"

#include "core/matterport/house_file.h"
#include "core/matterport/images.h"
#include "core/world/connectivity.h"
#include "core/world/data_folder.h"

namespace proreff {

CameraConf synthCameraConf(const SynthBuilding& building, const Intrinsics& intrinsics) {
    CameraConf conf;
    for (size_t v = 0; v < building.viewpoints.size(); ++v) {
        const std::vector<CameraView> rig = building.rig(v, intrinsics);
        const std::string& pano = building.viewpoints[v].id;
        for (size_t i = 0; i < rig.size(); ++i) {
            ConfImage image;
            image.pano = pano;
            image.camera = static_cast<int>(i / 6);
            image.yaw = static_cast<int>(i % 6);
            image.depthName = depthImagePath("", "", pano, image.camera, image.yaw).filename();
            image.colorName = colorImagePath("", "", pano, image.camera, image.yaw).filename();
            image.intrinsics = rig[i].intrinsics;
            image.intrinsics.width = image.intrinsics.height = 0;  // not part of the format
            image.camToWorld = rig[i].camToWorld;
            conf.images.push_back(std::move(image));
        }
    }
    return conf;
}

void writeBuildingFiles(const std::filesystem::path& root, const SynthBuilding& building,
                        const Intrinsics& intrinsics) {
    writeConnectivity(connectivityPath(root, building.scan), building.viewpoints);
    writeHouseFile(houseFilePath(root, building.scan), building.house);
    writeCameraConf(cameraConfPath(root, building.scan), synthCameraConf(building, intrinsics));
}

void writeSplitLists(const std::filesystem::path& root, const std::vector<ScanSplit>& scans) {
    std::vector<std::string> all;
    std::map<std::string, std::vector<std::string>> bySplit{
        {"train", {}}, {"val", {}}, {"test", {}}};
    for (const auto& s : scans) {
        all.push_back(s.scan);
        bySplit[s.split].push_back(s.scan);
    }
    writeScanList(scanListPath(root), all);
    for (const auto& [split, list] : bySplit) writeScanList(splitListPath(root, split), list);
}

}  // namespace proreff
