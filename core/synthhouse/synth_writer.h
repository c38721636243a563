#pragma once
// Writes SynthHouse buildings in the Matterport3D layout (the README's "File formats"), so the one
// set of real loaders reads them back. Images are rendered and written by the caller (app/), since
// rendering needs the renderer layer.
#include <filesystem>
#include <string>
#include <vector>

#include "core/geometry/camera.h"
#include "core/matterport/camera_conf.h"
#include "core/synthhouse/synth_building.h"

namespace proreff {

/// The .conf of a building: 18 images per viewpoint, in rig order (camera * 6 + yaw).
CameraConf synthCameraConf(const SynthBuilding& building, const Intrinsics& intrinsics);

/// Writes DATA/connectivity/<scan>_connectivity.json, DATA/<scan>/house_segmentations/<scan>.house
/// and DATA/<scan>/undistorted_camera_parameters/<scan>.conf. Throws DataError naming the file.
void writeBuildingFiles(const std::filesystem::path& root, const SynthBuilding& building,
                        const Intrinsics& intrinsics);

struct ScanSplit {
    std::string scan;
    std::string split;  ///< "train" | "val" | "test"
};

/// Writes DATA/scans.txt and DATA/scenes_{train,val,test}.txt (every split file, even if empty).
void writeSplitLists(const std::filesystem::path& root, const std::vector<ScanSplit>& scans);

}  // namespace proreff
