#pragma once
// The similarity calibration of an encoder (the README's "Stand-in encoders"): every patch
// of a set of encoded images is put in one row of the table by what its cell of the instance image
// shows, and the cosine similarity of the patch to the target's text embedding is summarised per
// row. Works for any Encoder whose inputs come with instance images.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/features/encoder.h"

namespace proreff {

/// The rows, in table order. A patch's target fraction is the share of its cell's pixels showing
/// an instance of the target category; its look-alike fraction likewise for the target's family.
enum class CalibrationRow {
    TargetFilling,     ///< target fraction >= fullFraction                 band (0.55, 1]
    TargetPartly,      ///< partialFraction <= target fraction < fullFraction  band 0.30 - 0.55
    TargetTrace,       ///< 0 < target fraction < partialFraction           no band
    LookAlikeFilling,  ///< no target, look-alike fraction >= fullFraction  band 0.25 - 0.45
    LookAlikePartly,   ///< no target, 0 < look-alike fraction < full       no band
    SameRoom,          ///< neither, dominant room is a target room         band 0.10 - 0.25
    Elsewhere,         ///< neither, any other room (or none)               band [-1, 0.15)
};
constexpr int kCalibrationRows = 7;

struct CalibrationOptions {
    float fullFraction = 0.8f;     ///< Default 0.8.
    float partialFraction = 0.2f;  ///< Default 0.2.
    /// Room codes of the "same room type" row. Empty (default): the rooms of the target instances
    /// found in the samples.
    std::vector<std::string> targetRooms;
};

struct CalibrationSample {
    EncoderInput input;  ///< needs instance and instances
    PatchGrid grid;      ///< the encoder's output for input
};

struct CalibrationBucket {
    CalibrationRow row = CalibrationRow::Elsewhere;
    std::string label;
    bool hasBand = false;
    float bandLow = 0, bandHigh = 0;
    size_t count = 0;
    float mean = 0, p5 = 0, median = 0, p95 = 0;  ///< 0 when count == 0

    /// True when the row has a band, patches, and the mean lies inside the band.
    bool meanInBand() const;
};

struct CalibrationReport {
    std::string encoder;
    std::string target;
    std::vector<std::string> targetRooms;
    std::vector<CalibrationBucket> buckets;  ///< kCalibrationRows entries, in CalibrationRow order

    const CalibrationBucket& bucket(CalibrationRow row) const {
        return buckets[static_cast<size_t>(row)];
    }
    /// A Markdown table: row, band, patches, mean, p5, median, p95, whether the mean is in band.
    std::string toMarkdown() const;
};

/// Streams samples one by one (so whole buildings need not be held in memory).
class CalibrationAccumulator {
  public:
    /// The target's text embedding comes from encoder.encodeText(targetCategory).
    CalibrationAccumulator(const Encoder& encoder, const std::string& targetCategory,
                           CalibrationOptions options = {});

    /// Throws DataError naming `source` when the instance image is missing, of the wrong type,
    /// smaller than the grid, has ids outside `instances`, or grid.dim differs from the encoder's.
    void add(const EncoderInput& input, const PatchGrid& grid,
             const std::string& source = "calibration sample");
    CalibrationReport report() const;

  private:
    struct Entry {
        float similarity;
        uint8_t row;
        int room;  ///< index into rooms_, -1 for none
    };
    int roomIndex(const std::string& room);

    std::string encoderName_;
    std::string target_;
    std::string family_;
    CalibrationOptions options_;
    Eigen::VectorXf text_;
    std::vector<std::string> rooms_;
    std::vector<bool> targetRoomSeen_;
    std::vector<Entry> entries_;
};

/// All samples at once; sample i is named "calibration sample i" in errors.
CalibrationReport measureCalibration(const Encoder& encoder,
                                     const std::vector<CalibrationSample>& samples,
                                     const std::string& targetCategory,
                                     const CalibrationOptions& options = {});

}  // namespace proreff
