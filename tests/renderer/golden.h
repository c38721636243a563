#pragma once
// Golden-image checks: compare a rendered image with tests/golden/<name>.png.
#include <opencv2/core.hpp>
#include <string>

namespace proreff::test {

/// GoogleTest check of img (CV_8UC3 RGB, or CV_8UC1) against PROREFF_TEST_GOLDEN_DIR/<name>.png.
/// A pixel is bad when a channel differs by more than maxChannelDiff; fails when more than
/// maxBadPixels are bad or the mean absolute channel difference exceeds maxMeanDiff, and then
/// writes <name>.actual.png and <name>.diff.png (|difference| x 8) next to the reference. With
/// UPDATE_GOLDEN=1 it (re)writes the reference instead. A missing reference fails, saying so.
void expectMatchesGolden(const std::string& name, const cv::Mat& img, int maxChannelDiff,
                         double maxMeanDiff, int maxBadPixels = 0);

/// The same against <dir>/<name>.png.
void expectMatchesGoldenIn(const std::string& dir, const std::string& name, const cv::Mat& img,
                           int maxChannelDiff, double maxMeanDiff, int maxBadPixels = 0);

/// GoogleTest check that an image is not blank: at least minDistinct distinct colours and at
/// least minShare of the pixels differ from the most common colour.
void expectNotBlank(const cv::Mat& img, int minDistinct = 4, double minShare = 0.05);

}  // namespace proreff::test
