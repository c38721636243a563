#pragma once
// A text-embedding table: the text side of an encoder role (DESIGN.md section 2). Real encoders
// have no text tower here, so a user makes the table once in their own environment (CLIP's text
// tower for the clip role, Talk2DINO's mapping for the dino role) and imports it; on SynthHouse
// the stand-ins write the same table from their own text side, so one path serves both.
// On disk, DATA/text/<role>.safetensors: tensor "embeddings" [N, E] (F32, F16 or BF16), and
// metadata "names" (a JSON list of the N names, in row order), "role" and "encoder".
#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

namespace proreff {

struct TextTable {
    std::string role;     ///< "dino", "clip"
    std::string encoder;  ///< what filled it ("synth-dino", "CLIP ViT-B/16 text tower" ...)
    std::vector<std::string> names;
    Eigen::MatrixXf embeddings;    ///< N x E, unit rows
    std::filesystem::path source;  ///< the file it was read from (messages)

    int dim() const { return int(embeddings.cols()); }
    /// The row of `name`. Throws UsageError "unknown word 'X' in the <role> text table (<file>);
    /// nearest: a, b, c".
    Eigen::VectorXf query(const std::string& name) const;
};

/// DATA/text/<role>.safetensors.
std::filesystem::path textTablePath(const std::filesystem::path& data, const std::string& role);

/// Reads and checks a table: names present, non-empty and distinct, one row per name, every value
/// finite, every row of unit norm (within 1e-3). `expectedDim` > 0 also checks the width (the
/// role's cloud). Throws DataError naming the file and the first bad name or row.
TextTable readTextTable(const std::filesystem::path& file, int expectedDim = 0);

/// Writes `table` (float32) through the output policy. Throws DataError naming the file, and
/// std::invalid_argument for a table that readTextTable would refuse.
void writeTextTable(const std::filesystem::path& file, const TextTable& table);

/// Up to `k` names of `names` closest to `word` (edit distance, then order), for messages.
std::vector<std::string> nearestNames(const std::vector<std::string>& names,
                                      const std::string& word, size_t k = 3);

}  // namespace proreff
