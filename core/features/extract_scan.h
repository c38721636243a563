#pragma once
// Feature extraction for one scan of a data folder: every rig image of every viewpoint is encoded
// into a patch grid, its depth resized to the grid and unprojected, and the points streamed into
// the scan's feature folder (core/features/feature_store.h).
#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>

#include "core/features/encoder.h"

namespace proreff {

struct ExtractResult {
    size_t viewpoints = 0;
    size_t images = 0;
    size_t points = 0;
};

/// Reads DATA/connectivity (viewpoint order), the scan's .conf, depth images and either colour
/// images or, for stand-in encoders, instance images + the .house (instance categories and rooms).
/// `onImage` is called after each image (for progress). `threads` 0 = all cores. The cloud is
/// stored under `role` (core/features/encoder_role.h; "" = the role the encoder's name implies,
/// a UsageError for an encoder whose name implies none).
/// Throws DataError naming the file on any bad input; nothing is left under the final names then.
ExtractResult extractScan(const std::filesystem::path& root, const std::string& scan,
                          const Encoder& encoder, const std::function<void()>& onImage = {},
                          int threads = 0, const std::string& role = "");

/// Number of rig images extractScan will read for the scan (for progress bars).
size_t countScanImages(const std::filesystem::path& root, const std::string& scan);

}  // namespace proreff
