#pragma once
// Reading and writing the undistorted camera parameters of a scan
// (undistorted_camera_parameters/<scan>.conf):
//
//   dataset matterport
//   n_images <n>
//   depth_directory undistorted_depth_images
//   color_directory undistorted_color_images
//   intrinsics_matrix <fx> 0 <cx>  0 <fy> <cy>  0 0 1     (applies to the scan lines after it)
//   scan <pano>_d<cam>_<yaw>.png <pano>_i<cam>_<yaw>.jpg <16 numbers: camera-to-world, row-major>
//
// The extrinsics follow core/geometry/camera.h (x right, y up, looking along -z; world z up).
#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "core/geometry/camera.h"

namespace proreff {

struct ConfImage {
    std::string depthName;  ///< "<pano>_d<cam>_<yaw>.png"
    std::string colorName;  ///< "<pano>_i<cam>_<yaw>.jpg"
    std::string pano;
    int camera = 0;
    int yaw = 0;
    Intrinsics intrinsics;  ///< width and height are 0: the .conf does not carry them
    Eigen::Matrix4d camToWorld = Eigen::Matrix4d::Identity();
};

struct CameraConf {
    std::string dataset = "matterport";
    std::string depthDirectory = "undistorted_depth_images";
    std::string colorDirectory = "undistorted_color_images";
    std::vector<ConfImage> images;  ///< in file order

    /// The images of one panorama, in file order; empty when there are none. The pointers stay
    /// valid while `images` is not modified.
    std::vector<const ConfImage*> imagesOf(const std::string& pano) const;
};

/// Reads and validates a .conf file. Throws DataError naming the file, the line and the problem:
/// missing file, unknown keyword, wrong field count, non-numeric or non-finite number, an
/// intrinsics matrix not of the form "fx 0 cx 0 fy cy 0 0 1" (fx, fy > 0), a scan line before any
/// intrinsics_matrix, an image name not of the form above (or colour and depth names that
/// disagree), a camera-to-world matrix whose last row is not 0 0 0 1 or whose rotation is not
/// orthonormal (1e-3), n_images missing, repeated or disagreeing with the scan lines.
CameraConf readCameraConf(const std::filesystem::path& path);

/// Parses the text of a .conf file; `nameForErrors` is the file name DataError reports.
CameraConf parseCameraConf(std::string_view text, const std::string& nameForErrors);

/// The .conf text; an intrinsics_matrix line is written before each run of images sharing the
/// same intrinsics. Empty depth/colour names are made from pano, camera and yaw. Throws
/// DataError (naming `nameForErrors`) for image names the reader would reject, names with
/// whitespace and non-finite numbers.
std::string formatCameraConf(const CameraConf& conf, const std::string& nameForErrors);

/// Writes formatCameraConf(conf) atomically (temporary file + rename), creating parent folders.
void writeCameraConf(const std::filesystem::path& path, const CameraConf& conf);

/// Splits "<pano>_<letter><cam>_<yaw>.<ext>" (e.g. "abc_d1_4.png" with letter 'd', ext "png").
/// False when `name` is not of that form (empty pano, non-digit indices, other letter or ext).
bool splitImageName(std::string_view name, char letter, std::string_view ext, std::string& pano,
                    int& camera, int& yaw);

}  // namespace proreff
