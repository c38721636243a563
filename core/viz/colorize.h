#pragma once
// False-colour views of single-channel images (for figures, golden tests and the studio).
#include <opencv2/core.hpp>
#include <string>

namespace proreff {

/// CV_32FC1 values mapped through a colour map over [minValue, maxValue] (clamped) into RGB
/// CV_8UC3; pixels equal to 0 become `emptyColor` when zeroIsEmpty (depth: nothing hit).
cv::Mat colorizeScalar(const cv::Mat& values, float minValue, float maxValue,
                       const std::string& map = "viridis", bool zeroIsEmpty = true,
                       const cv::Vec3b& emptyColor = cv::Vec3b(0, 0, 0));

/// CV_16UC1 instance ids as distinct RGB colours (a fixed hash of the id); id 0 is black.
cv::Mat colorizeInstances(const cv::Mat& ids);

/// The colour colorizeInstances() gives an id.
cv::Vec3b instanceColor(uint16_t id);

}  // namespace proreff
