#pragma once
// What the stand-in encoders are told about a scan, shared by extraction and calibration so both
// encode every image identically: the instance table of a .house and the per-image view seed.
#include <cstdint>
#include <string>
#include <vector>

#include "core/features/encoder.h"
#include "core/matterport/house.h"

namespace proreff {

/// Instance id (object index + 1) -> category name (house.categories), room code
/// (house.regions) and a per-instance seed from the scan name. Entry 0 (no instance) is empty;
/// objects without a category or region get an empty name or room.
std::vector<InstanceInfo> instanceInfos(const House& house, const std::string& scan);

/// The EncoderInput::viewSeed of rig image `rigIndex` (camera * 6 + yaw) of a panorama.
uint64_t viewSeed(const std::string& scan, const std::string& pano, int rigIndex);

}  // namespace proreff
