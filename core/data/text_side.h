#pragma once
// The text side of one encoder role on a data folder (DESIGN.md section 2): the role's table
// DATA/text/<role>.safetensors (core/features/text_table.h) when the folder has one, else the
// text side of the stand-in that filled the role's cloud. Every verb that takes a query asks
// here, so SynthHouse and Matterport3D data take one path.
#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>

#include "core/data/data_profile.h"
#include "core/features/feature_store.h"
#include "core/features/text_table.h"

namespace proreff {

class TextSide {
  public:
    /// `cloud`: the meta of the role's cloud (its role, encoder and width). Reads the table now.
    /// Throws DataError naming the table when it is malformed or its width is not the cloud's.
    TextSide(const DataProfile& profile, const FeatureMeta& cloud);

    /// Unit embedding of `word` (cloud width). Throws UsageError for a word the table lacks
    /// (naming the nearest ones), or when the cloud has no text side: an encoder that is not a
    /// stand-in and no table (the message names the file `proreff text-table import` makes).
    Eigen::VectorXf embed(const std::string& word) const;

    /// The table's file, or the stand-in's name: where embed's vectors come from ("none").
    std::string source() const;
    /// False when embed can only throw (no table and no stand-in).
    bool available() const { return table_ || standIn_; }
    /// The table, when the role has one.
    const TextTable* table() const { return table_ ? &*table_ : nullptr; }

  private:
    std::filesystem::path root_;
    FeatureMeta cloud_;
    std::optional<TextTable> table_;
    std::unique_ptr<Encoder> standIn_;
};

}  // namespace proreff
