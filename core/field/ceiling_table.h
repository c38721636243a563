#pragma once
// The empirical ceiling's level summaries (DESIGN.md 1.8; proreff-empirical and eval-field's
// "empirical" read them): per target category and level, the K-means summary of the embeddings a
// perfect field trained on a split would predict (core/search/shell_samples.h), measured once by
// `proreff ceiling`.
// On disk, a safetensors file: per category c and level l the tensors "c/l/centroids" [K, E],
// "c/l/sigma" [K] and "c/l/sizes" [K] (float32); metadata "categories" and "radii" (JSON lists),
// "pairs" (JSON: category -> pairs per level), "dim", "clusters", "encoder", "source" (which data
// and split), "shell_width".
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "core/cluster/cluster_summary.h"

namespace proreff {

struct CeilingTable {
    std::vector<double> radii;
    int dim = 0;
    int clusters = 0;
    double shellWidth = 0;
    std::string encoder;  ///< the encoder of the clouds it was measured on
    std::string source;  ///< the data and split it was measured on, e.g. "synthhouse:paper:1 train"
    std::map<std::string, std::vector<ClusterSummary>> levels;  ///< per category, one per radius
    std::map<std::string, std::vector<size_t>> pairs;           ///< per category, per radius
    std::filesystem::path file;                                 ///< where it was read from

    /// The summaries of `category`. Throws DataError naming the file when the table has none of
    /// it (listing the nearest names it has).
    const std::vector<ClusterSummary>& of(const std::string& category) const;
};

/// Writes the table through the output policy. Throws std::invalid_argument when a category has
/// not one summary per radius or a summary is not clusters x dim; DataError on an I/O failure.
void writeCeilingTable(const std::filesystem::path& file, const CeilingTable& table);

/// Reads a table. Throws DataError naming the file: unreadable, metadata missing or malformed, a
/// tensor missing or of the wrong shape, a centroid not of unit norm.
CeilingTable readCeilingTable(const std::filesystem::path& file);

}  // namespace proreff
