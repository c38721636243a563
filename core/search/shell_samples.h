#pragma once
// What a perfect field would predict, measured instead of learned (DESIGN.md 1.8, the ceilings):
// the embeddings found at distance ~r from a category's instances. The field learns from pairs of
// points of one viewpoint's observation (its training scene), so the measurement takes the same
// pairs: in each observation, the points inside a box of the category (grown by boxMargin) are its
// target points; a sample of them (targetPoints) is paired with every point of the same
// observation whose distance to it lies in the level's shell [r (1 - w), r (1 + w)], and those
// points' embeddings are kept, reservoir-sampled per (category, level). K-means summarises them
// like the field's predictions (proreff_planner.h). Boxes come from the .house, so the same code
// serves SynthHouse and Matterport3D.
#include <map>
#include <string>
#include <vector>

#include "core/cluster/cluster_summary.h"
#include "core/util/rng.h"

namespace proreff {

class SearchWorld;

struct ShellOptions {
    std::vector<double> radii{0.1, 1.0};  ///< one shell per level radius, metres
    double shellWidth = 0.25;             ///< relative half-width w of a shell
    double boxMargin = 0.05;              ///< metres around a box still counting as the object
    size_t targetPoints = 32;             ///< target points sampled per observation and category
    size_t sampleCap = 20000;             ///< embeddings kept per (category, level)
    uint64_t seed = 1;                    ///< of the target and reservoir draws
};

class ShellSampler {
  public:
    /// Throws std::invalid_argument for dim <= 0, no radii, a radius <= 0, a width outside
    /// [0, 1) or a zero cap.
    ShellSampler(int dim, ShellOptions options = {});

    /// Adds every viewpoint observation of `world`'s `encoder` cloud for `categories` (empty:
    /// world.targetCategories()). Deterministic for the same worlds in the same order. Throws
    /// UsageError when the cloud is not open, std::invalid_argument when its width is not dim.
    void addWorld(const SearchWorld& world, const std::string& encoder,
                  std::vector<std::string> categories = {});

    /// Categories with at least one pair at every level, sorted.
    std::vector<std::string> categories() const;
    /// Pairs seen for (category, level) before the cap (0 when none).
    size_t pairs(const std::string& category, size_t level) const;
    /// Target points seen for the category over all observations (0 when none).
    size_t targetPoints(const std::string& category) const;
    /// The K-means summary of the kept embeddings of (category, level). Throws
    /// std::invalid_argument when there are fewer than options.k of them.
    ClusterSummary summary(const std::string& category, size_t level,
                           const KMeansOptions& options) const;
    const ShellOptions& options() const { return options_; }
    int dim() const { return dim_; }

  private:
    struct Reservoir {
        std::vector<float> rows;  ///< kept embeddings, dim floats each
        size_t seen = 0;
    };
    struct CategorySamples {
        std::vector<Reservoir> levels;
        size_t targets = 0;
    };
    /// Offers one embedding (float16 bits) to a reservoir.
    void offer(Reservoir& reservoir, const uint16_t* embedding);

    int dim_;
    ShellOptions options_;
    Rng rng_;
    std::map<std::string, CategorySamples> samples_;
};

}  // namespace proreff
