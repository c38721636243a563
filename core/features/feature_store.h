#pragma once
// Feature point clouds on disk, one folder per scan and encoder role
// (core/features/encoder_role.h):
//   DATA/<scan>/features/<role>/positions.npy   float32 [n, 3]   world frame, metres
//                                  embeddings.npy  float16 [n, E]   unit patch embeddings
//                                  viewpoint.npy   int32   [n]      index into meta.viewpoints
//                                  camera.npy      uint8   [n]      rig image (camera * 6 + yaw)
//                                  meta.json       role, encoder, its fingerprint, dim, grid,
//                                                  viewpoint order, points
// Written streaming (bounded memory) and atomically; read back memory-mapped (zero copy).
#include <cstdint>
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "core/features/feature_cloud.h"
#include "core/io/npy.h"

namespace proreff {

struct FeatureMeta {
    std::string encoder;  ///< "synth-dino", "synth-clip", "torchscript:..."
    int dim = 0;
    int gridRows = 0, gridCols = 0;
    std::vector<std::string> viewpoints;  ///< viewpoint ids, in the order viewpoint.npy indexes
    size_t points = 0;
    /// "dino", "clip"; the writer fills it from the encoder's name when empty (an old cloud
    /// without one reads as its stand-in's role).
    std::string role;
    std::string encoderFingerprint;  ///< Encoder::fingerprint(); "" in an old cloud
};

/// A cloud's meta.json. Throws DataError naming the file when it is missing or malformed.
FeatureMeta readFeatureMeta(const std::filesystem::path& file);

/// The cloud of a role to read: DATA/<scan>/features/<role>, or the folder the role's clouds had
/// before roles (features/synth-dino, features/synth-clip) when only that one exists. `role` may
/// be a role or a stand-in's name. Throws UsageError for a name that says no role.
std::filesystem::path featureDir(const std::filesystem::path& root, const std::string& scan,
                                 const std::string& role);

/// Where a new cloud of `role` is written: always DATA/<scan>/features/<role>. Throws as
/// featureDir.
std::filesystem::path roleFeatureDir(const std::filesystem::path& root, const std::string& scan,
                                     const std::string& role);

/// A kill between finish()'s two renames leaves `dir` missing and the previous complete cloud in
/// "<dir>.old": this moves it back (the writer and extraction's up-to-date test call it; a
/// reader reads "<dir>.old" in place). True when it did.
bool recoverCutSwap(const std::filesystem::path& dir);

/// Streams chunks of points into the four arrays of a staging folder "<dir>.partial"; finish()
/// writes meta.json and swaps the staging folder into place, so `dir` always holds either the
/// previous complete cloud or the new one. Without finish() the staging folder is removed.
class FeatureCloudWriter {
  public:
    FeatureCloudWriter(const std::filesystem::path& dir, FeatureMeta meta);
    ~FeatureCloudWriter();
    /// Throws DataError when the chunk's dim differs from the meta's.
    void append(const FeatureCloud& chunk);
    void finish();

  private:
    /// Closes the streams and removes the staging folder.
    void discardStaging() noexcept;

    std::filesystem::path dir_, staging_;
    FeatureMeta meta_;
    bool finished_ = false;
    std::unique_ptr<NpyStreamWriter> positions_, embeddings_, viewpoint_, camera_;
};

/// A stored feature cloud, memory-mapped. Throws DataError naming the file when a file is missing,
/// has the wrong dtype or shape, disagrees with meta.json (point count, dim), or holds a bad row
/// (core/features/cloud_check.h: non-finite position, NaN or zero embedding, index out of range).
class StoredFeatureCloud {
  public:
    explicit StoredFeatureCloud(const std::filesystem::path& dir);

    const FeatureMeta& meta() const { return meta_; }
    /// The folder read (its "<dir>.old" when a cut swap is read in place).
    const std::filesystem::path& dir() const { return dir_; }
    size_t size() const { return meta_.points; }
    int dim() const { return meta_.dim; }
    std::span<const float> positions() const { return positions_.values<float>(); }  ///< 3n
    std::span<const uint16_t> embeddings() const { return embeddings_.values<uint16_t>(); }
    std::span<const int32_t> viewpoints() const { return viewpoint_.values<int32_t>(); }
    std::span<const uint8_t> cameras() const { return camera_.values<uint8_t>(); }
    /// Embedding of point i as floats (dim values written to out).
    void embedding(size_t i, float* out) const;
    /// Drops the resident pages of the mapped arrays (MappedFile::dropResidentPages); the
    /// cloud stays usable.
    void dropResidentPages() const noexcept;

  private:
    std::filesystem::path dir_;
    FeatureMeta meta_;
    NpyArray positions_, embeddings_, viewpoint_, camera_;
};

}  // namespace proreff
