#pragma once
// Image files and simple figure composition. Colour images are CV_8UC3 in RGB order throughout
// (OpenCV's BGR appears only inside these functions).
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace proreff {

/// Writes a PNG atomically (temporary file + rename), creating missing folders. Accepts CV_8UC1,
/// CV_8UC3 (RGB), CV_8UC4 (RGBA) and CV_16UC1. Throws DataError naming the file on failure.
void writePng(const std::string& path, const cv::Mat& image);

/// Reads a PNG as CV_8UC3 RGB (grey and alpha are converted). Throws DataError naming the file
/// when it is missing or not an image.
cv::Mat readPng(const std::string& path);

/// Draws a colour bar of the map into rect of an RGB image with `ticks` (>= 2) labelled values from
/// minValue to maxValue: vertical (min at the bottom) when rect is taller than wide, labels to its
/// right; horizontal otherwise, labels below. A caption (what the values are) goes above the bar,
/// starting at its left edge. Parts outside the image are clipped.
void drawColorBar(cv::Mat& image, const cv::Rect& rect, const std::string& map, float minValue,
                  float maxValue, int ticks = 5, const std::string& caption = "");

/// Images placed left to right, `gap` pixels apart, top-aligned on a background colour (RGB).
/// Grey images are converted to RGB. An empty list gives an empty Mat.
cv::Mat sideBySide(const std::vector<cv::Mat>& images, int gap = 4,
                   const cv::Scalar& background = cv::Scalar(255, 255, 255));

/// The image with a strip of `height` pixels above it holding the title, black on white.
cv::Mat withTitle(const cv::Mat& image, const std::string& title, int height = 22);

}  // namespace proreff
