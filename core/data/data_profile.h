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
    /// Reads DATA: Synthetic when it holds synthhouse.json, else Matterport. Never throws for a
    /// folder without the manifest.
    explicit DataProfile(std::filesystem::path root);

    DataKind kind() const { return kind_; }
    const std::filesystem::path& root() const { return root_; }
    /// Whether a .house category is a search target (core/data/target_categories.h).
    bool isTarget(const HouseCategory& category) const;
    /// The data's own target names: SynthHouse's catalogue targets (its order); empty for
    /// Matterport data (its targets are the categories of each building's .house that isTarget
    /// keeps).
    const std::vector<std::string>& targetNames() const { return targetNames_; }
    /// The encoder whose text side answers for clouds of `encoder` on this data (the stand-ins
    /// with the world's confusion knobs). Throws UsageError for an unknown encoder, DataError for
    /// a malformed manifest.
    std::unique_ptr<Encoder> textEncoder(const std::string& encoder) const;

  private:
    std::filesystem::path root_;
    DataKind kind_ = DataKind::Matterport;
    std::vector<std::string> targetNames_;
};

}  // namespace proreff
