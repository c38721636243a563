#pragma once
// The per-image files of a scan in the Matterport3D layout (the README's "File formats"), and their
// paths. Colour: JPEG, RGB. Depth: 16-bit PNG, 0.25 mm per unit, 0 = no reading. Instance ids
// (SynthHouse only): 16-bit PNG.
// Every reader throws DataError naming the file when it is missing or undecodable, has the wrong
// channel count or bit depth, or differs from the `expected` size (when one is given).
// Every writer creates the parent folders and writes atomically (temporary file + rename).
#include <filesystem>
#include <string>

#include <opencv2/core.hpp>

namespace proreff {

/// root/scan/undistorted_color_images/<pano>_i<camera>_<yaw>.jpg
std::filesystem::path colorImagePath(const std::filesystem::path& root, const std::string& scan,
                                     const std::string& pano, int camera, int yaw);
/// root/scan/undistorted_depth_images/<pano>_d<camera>_<yaw>.png
std::filesystem::path depthImagePath(const std::filesystem::path& root, const std::string& scan,
                                     const std::string& pano, int camera, int yaw);
/// root/scan/synth_instance_images/<pano>_n<camera>_<yaw>.png
std::filesystem::path instanceImagePath(const std::filesystem::path& root, const std::string& scan,
                                        const std::string& pano, int camera, int yaw);
/// root/scan/undistorted_camera_parameters/<scan>.conf
std::filesystem::path cameraConfPath(const std::filesystem::path& root, const std::string& scan);
/// root/scan/house_segmentations/<scan>.house
std::filesystem::path houseFilePath(const std::filesystem::path& root, const std::string& scan);

/// CV_8UC3 in RGB order. A JPEG must end with its end-of-image marker (a truncated one is an
/// error, not a grey-filled image).
cv::Mat readColorImage(const std::filesystem::path& path, cv::Size expected = {});
/// `rgb` must be CV_8UC3 in RGB order; quality 0..100. Writes a JPEG.
void writeColorImage(const std::filesystem::path& path, const cv::Mat& rgb, int quality = 90);

/// CV_32FC1 in metres (unit / 4000); 0 stays 0 (no reading). The PNG must be 16-bit, 1 channel.
cv::Mat readDepthImage(const std::filesystem::path& path, cv::Size expected = {});
/// `metres` is CV_32FC1 or CV_64FC1; rounded to 0.25 mm units. Values <= 0, NaN or beyond
/// 16.38 m are written as 0 (no reading).
void writeDepthImage(const std::filesystem::path& path, const cv::Mat& metres);

/// CV_16UC1 instance ids. The PNG must be 16-bit, 1 channel.
cv::Mat readInstanceImage(const std::filesystem::path& path, cv::Size expected = {});
/// `ids` must be CV_16UC1. Writes a 16-bit PNG.
void writeInstanceImage(const std::filesystem::path& path, const cv::Mat& ids);

}  // namespace proreff
