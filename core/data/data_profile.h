#pragma once
// The dataset seam (DESIGN.md section 2): what the method's modules (core/search, core/field,
// core/features, core/eval) need to know of a data folder, read once from it, so that none of
// them names the generated world: which kind of data it is (SynthHouse, written by `proreff
// generate`, or real Matterport3D), which .house categories are search targets, the data's own
// target names, and the encoder that gives a cloud's text side on this data.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "core/features/encoder.h"
#include "core/matterport/house.h"

namespace proreff {

enum class DataKind { Synthetic, Matterport };

class DataProfile {
  public:
    /// Reads DATA: Synthetic when it holds synthhouse.json, else Matterport (with the target list
    /// DATA/targets.txt when present: one name per line, '#' comments). Throws DataError naming
    /// targets.txt when it lists a name twice or none.
    explicit DataProfile(std::filesystem::path root);

    DataKind kind() const { return kind_; }
    const std::filesystem::path& root() const { return root_; }
    /// Whether a .house category is a search target (core/data/target_categories.h), and on
    /// Matterport data with a target list, listed.
    bool isTarget(const HouseCategory& category) const;
    /// The name its targets are asked by: the raw name on SynthHouse, the mpcat40 name on
    /// Matterport data (core/data/target_categories.h targetNameOf).
    std::string targetName(const HouseCategory& category) const;
    /// The data's own target names: SynthHouse's catalogue targets (its order); on Matterport
    /// data the list of DATA/targets.txt when present, else empty (the targets are then each
    /// building's .house categories that isTarget keeps).
    const std::vector<std::string>& targetNames() const { return targetNames_; }
    /// The encoder `spec` ("synth-dino", "synth-clip", "torchscript:PATH") as this data makes
    /// it: the stand-ins with the world's confusion knobs and language prior; grid 0 = the
    /// encoder's own. Throws UsageError for an unknown spec, DataError for a malformed manifest.
    std::unique_ptr<Encoder> encoder(const std::string& spec, int grid = 0) const;

  private:
    std::filesystem::path root_;
    DataKind kind_ = DataKind::Matterport;
    std::vector<std::string> targetNames_;
    bool listed_ = false;  ///< Matterport data with DATA/targets.txt
};

/// DATA/targets.txt.
std::filesystem::path targetListPath(const std::filesystem::path& data);

}  // namespace proreff
