#pragma once
// The encoder interface: an image to a patch grid of L2-normalised embeddings, and (for encoders
// that have a language side) an object name to a text embedding in the same space.
#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace proreff {

/// rows x cols patches, each a unit vector of `dim` floats, row-major (patch (r, c) at
/// data[(r * cols + c) * dim]). Patch rows run top to bottom over the image.
struct PatchGrid {
    int rows = 0, cols = 0, dim = 0;
    std::vector<float> data;

    const float* patch(int r, int c) const { return data.data() + (size_t(r) * cols + c) * dim; }
    float* patch(int r, int c) { return data.data() + (size_t(r) * cols + c) * dim; }
};

/// What a stand-in encoder needs to know about an instance id of an instance image.
struct InstanceInfo {
    std::string category;  ///< object category name ("kettle", "wall", "floor" ...)
    std::string room;      ///< Matterport region code of the room it stands in ("k", "l" ...)
    uint32_t seed = 0;     ///< per-instance identity (appearance varies between instances)
};

/// One image to encode. Real encoders read `rgb`; stand-ins read `instance` and `instances`.
struct EncoderInput {
    cv::Mat rgb;                                           ///< CV_8UC3, RGB order; may be empty
    cv::Mat instance;                                      ///< CV_16UC1 instance ids (0 = none)
    const std::vector<InstanceInfo>* instances = nullptr;  ///< indexed by instance id
    uint64_t viewSeed = 0;                                 ///< makes per-view noise reproducible
};

class Encoder {
  public:
    virtual ~Encoder() = default;
    virtual std::string name() const = 0;
    virtual int dim() const = 0;
    virtual int gridRows() const = 0;
    virtual int gridCols() const = 0;
    /// What identifies the encoder's output (weights, input size, knobs) beyond its name: two
    /// encoders with equal fingerprints make equal clouds. Default: the name.
    virtual std::string fingerprint() const { return name(); }
    /// Throws DataError / std::invalid_argument on an input it cannot encode.
    virtual PatchGrid encode(const EncoderInput& input) const = 0;
    /// Unit text embedding of an object name. Throws UsageError if the encoder has no text side.
    virtual Eigen::VectorXf encodeText(const std::string& text) const = 0;
    /// True for stand-ins that encode instance images (then `rgb` need not be read).
    virtual bool readsInstances() const { return false; }
};

}  // namespace proreff
