#pragma once
// The calibration table measured on a data folder: the rig images of some scans are encoded as
// extraction encodes them (core/features/instance_infos.h) and every patch is put in a row of the
// table once per target category (core/features/calibration.h), then the targets are pooled.
#include <cstddef>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "core/features/calibration.h"
#include "core/features/calibration_pool.h"
#include "core/features/confusion.h"
#include "core/features/encoder.h"

namespace proreff {

struct CalibrationRunOptions {
    std::vector<std::string> scans;  ///< empty (default): every scan of DATA/scans.txt
    /// The candidate targets, e.g. synthCatalogue().targetCategories(). Required (non-empty).
    std::vector<std::string> targetCategories;
    /// At most this many targets, the first in candidate order of those present. 0 (default): all.
    size_t maxTargets = 0;
    /// At most this many images, evenly spaced over the images that show a target (in scan,
    /// .conf order). 0 (default): every such image.
    size_t maxImages = 0;
    CalibrationOptions calibration;  ///< row thresholds and the default target rooms
    /// Per target (any spelling normalizeCategoryName accepts): the room codes of its "same room
    /// type" row, e.g. the rooms of the catalogue's room prior. A target not in the map gets
    /// calibration.targetRooms (by default: the rooms its instances stand in, unusual placements
    /// included).
    std::map<std::string, std::vector<std::string>> targetRooms;
    /// Spins (every rig image of a viewpoint) encoded for the confusion table, evenly spaced over
    /// the scans' viewpoints in scan, .conf order. 0 (default): every viewpoint; -1: no table.
    long maxSpins = 0;
    ConfusionOptions confusion;
    int threads = 0;  ///< 0 = all cores
    /// Called after each encoded image with the number of images to encode (progress); the
    /// confusion pass calls it again from 1 with its own total.
    std::function<void(size_t total)> onImage;
};

struct CalibrationRun {
    std::vector<std::string> scans;
    std::vector<std::string> targets;  ///< candidates present in the scans, candidate order
    size_t imagesRead = 0;             ///< rig images whose instance image was read
    size_t imagesWithTarget = 0;       ///< of those, the ones showing one of `targets`
    size_t imagesEncoded = 0;
    std::vector<CalibrationReport> perTarget;  ///< in `targets` order
    PooledCalibration pooled;
    size_t spinsEncoded = 0;
    std::vector<TargetConfusion> confusion;  ///< in `targets` order; empty with maxSpins -1
};

/// Targets: the candidate categories with an object in one of the scans' .house files (names
/// compared after normalizeCategoryName). Every image of the sample is encoded once and added to
/// every target's accumulator, so a target's look-alike and room rows also come from images where
/// it is not seen. Real encoders (not readsInstances) get the colour images; the instance images
/// are read in any case. The confusion table encodes whole spins again (every image, target or
/// not). Throws DataError naming the file on any missing or bad file (.house,
/// .conf, instance or colour image), and naming DATA when no target is present or no image shows
/// one. Throws UsageError when options.targetCategories is empty.
CalibrationRun calibrateOnData(const std::filesystem::path& root, const Encoder& encoder,
                               const CalibrationRunOptions& options = {});

}  // namespace proreff
