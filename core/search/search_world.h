#pragma once
// One building, loaded once for all episodes and agents in it (read-only, thread-safe after
// construction): the navigation graph, floors, goal viewpoints per target category, and, per
// encoder, the memory-mapped feature cloud with each viewpoint's point range (its 18-image
// observation) and the text-query embeddings of target names.
#include <Eigen/Core>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <span>
#include <string>
#include <vector>

#include "core/data/data_profile.h"
#include "core/features/encoder_role.h"
#include "core/features/feature_store.h"
#include "core/world/goal_viewpoints.h"
#include "core/world/nav_graph.h"

namespace proreff {

/// The points of one viewpoint's observation in one encoder's stored cloud: [begin, end).
struct PointRange {
    size_t begin = 0, end = 0;
    size_t size() const { return end - begin; }
};

/// The global embedding of every rig image of every viewpoint's observation in one encoder's
/// cloud: the normalised mean of the embeddings of the image's points (those of the viewpoint's
/// range with that camera index), images of a viewpoint in camera order.
struct ImageEmbeddings {
    int dim = 0;
    std::vector<float> values;  ///< image-major, dim floats each
    std::vector<size_t> first;  ///< per graph node its first image; first[nodeCount] = images
    /// The indices of `node`'s images: [first[node], first[node + 1]).
    PointRange images(int node) const {
        return {first.at(size_t(node)), first.at(size_t(node) + 1)};
    }
    const float* image(size_t i) const { return values.data() + i * size_t(dim); }
};

struct SearchWorldOptions {
    /// Encoder roles whose clouds are opened (core/features/encoder_role.h: "dino" always, "clip"
    /// for qf-clip / cow; a stand-in's name means its role). An empty list opens no cloud
    /// (enough for making challenges).
    std::vector<std::string> encoders{kDinoRole, kClipRole};
    /// Derive the goal viewpoints of every target category. SynthHouse data reads every instance
    /// image (seconds per building); `search` takes the goals from the challenges instead.
    /// Default true.
    bool goals = true;
    GoalOptions goalOptions;
};

class SearchWorld {
  public:
    /// Opens DATA/<scan>: connectivity, .house, floors, the feature cloud of every encoder.
    /// Throws DataError naming the file when one is missing or inconsistent (e.g. a cloud whose
    /// viewpoints are not the graph's), UsageError for an unknown scan.
    SearchWorld(const std::filesystem::path& root, const std::string& scan,
                const SearchWorldOptions& options = {});
    ~SearchWorld();

    const std::string& scan() const { return scan_; }
    const std::filesystem::path& root() const { return root_; }
    const NavGraph& graph() const { return graph_; }
    /// What kind of data the folder holds, its targets and text encoders (read once).
    const DataProfile& profile() const { return profile_; }
    /// Floor of each graph node (0 = lowest).
    const std::vector<int>& floors() const { return floors_; }

    /// Every accessor below takes an encoder role ("dino", "clip"; a stand-in's name means its
    /// role) and throws UsageError naming it when its cloud was not opened.
    bool hasEncoder(const std::string& role) const;
    const StoredFeatureCloud& cloud(const std::string& role) const;
    /// The points the 360-degree spin at `node` observes in the role's cloud.
    PointRange observation(const std::string& role, int node) const;

    /// Unit text embedding of `target` in the role's space (computed once, cached), from the
    /// role's text side (core/data/text_side.h: its table DATA/text/<role>.safetensors, else the
    /// stand-in's). Throws DataError for a bad table (naming it), UsageError for an unknown word
    /// (naming the nearest) or a cloud without a text side.
    const Eigen::VectorXf& textQuery(const std::string& role, const std::string& target) const;

    /// Cosine similarity of every stored point of `encoder`'s cloud to textQuery(encoder, target),
    /// computed once per (encoder, target) on first use (multi-threaded) and cached; thread-safe.
    std::span<const float> similarities(const std::string& encoder,
                                        const std::string& target) const;

    /// The rig images' global embeddings of `encoder`'s cloud, computed once per encoder on
    /// first use (multi-threaded) and cached; thread-safe. An image whose embeddings sum to zero
    /// is left out. Throws UsageError naming the encoder when it was not opened.
    const ImageEmbeddings& imageEmbeddings(const std::string& encoder) const;

    /// Drops the resident pages of every mapped cloud (they are read from disk again when used):
    /// bounds the memory of a benchmark that visits many buildings.
    void dropResidentPages() const noexcept;

    /// Every category name an object of the .house carries, as the data profile names targets
    /// (raw names on SynthHouse, mpcat40 names on Matterport data; sorted; empty without a
    /// .house). objects(), distanceToCategory() and goalNodes() take these names.
    const std::vector<std::string>& categories() const { return categories_; }

    /// The target categories among them (the data profile's rule), sorted.
    const std::vector<std::string>& targetCategories() const { return targetCategories_; }

    /// The .house objects of `category` (empty when it has none).
    const std::vector<HouseObject>& objects(const std::string& category) const;

    /// Metres from node's viewpoint to the nearest object box of `category` (+inf when the
    /// building has none; NaN without a .house).
    double distanceToCategory(const std::string& category, int node) const;

    /// Target categories present in the building (sorted) and the goal nodes of each.
    const std::map<std::string, std::vector<int>>& goalNodes() const { return goals_; }

  private:
    struct EncoderData;
    EncoderData& encoderData(const std::string& role) const;
    std::filesystem::path root_;
    std::string scan_;
    DataProfile profile_;
    NavGraph graph_;
    std::vector<int> floors_;
    std::map<std::string, std::vector<int>> goals_;
    std::vector<std::string> categories_, targetCategories_;
    bool hasHouse_ = false;
    std::vector<Eigen::Vector3d> nodePositions_;
    std::map<std::string, std::vector<HouseObject>> objectsByCategory_;
    std::map<std::string, std::unique_ptr<EncoderData>> encoders_;
    mutable std::mutex textMutex_;
    mutable std::mutex similarityMutex_;
};

}  // namespace proreff
