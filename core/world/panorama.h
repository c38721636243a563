#pragma once
// 360-degree panoramas of one viewpoint, stitched from its rig images (the human-study viewer).
//
// Directions follow core/geometry/camera.h (world z up). The panorama is an equirectangular
// window: continuous x in [0, width) runs from azimuth +pi at x = 0 down to -pi at x = width
// (turning right, clockwise seen from above), continuous y in [0, height) from pitchMax at y = 0
// down to pitchMin at y = height. Pixel (column c, row r) covers [c, c+1) x [r, r+1) and shows the
// ray through its centre (c + 0.5, r + 0.5). The rig images are treated as seen from one point:
// only camera rotations matter, the few centimetres between the rig's cameras are ignored.
#include <Eigen/Core>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "core/geometry/camera.h"

namespace proreff {

struct PanoramaImage {
    cv::Mat rgb;        ///< CV_8UC3, RGB
    CameraView camera;  ///< intrinsics.width/height are the size of `rgb`
};

/// Every colour image of viewpoint `pano` of `scan` under the data folder `root`, in .conf file
/// order, each with its camera from root/scan/undistorted_camera_parameters/<scan>.conf. Reads the
/// images on `threads` threads (0 = all cores). Throws DataError naming the .conf when it is
/// missing or invalid or lists no image of `pano`, and naming the image when one is missing or
/// undecodable.
std::vector<PanoramaImage> readPanoramaImages(const std::filesystem::path& root,
                                              const std::string& scan, const std::string& pano,
                                              int threads = 0);

struct PanoramaLayout {
    int width = 2048;
    int height = 640;
    /// Radians at the top and bottom edges. Default +-50 degrees: the rig's tilted cameras
    /// (+-30 degrees, about 63 degrees of vertical field) leave gaps beyond about +-51.
    double pitchMax = 50.0 * M_PI / 180.0;
    double pitchMin = -50.0 * M_PI / 180.0;
};

/// atan2(y, x) of a world direction, in [-pi, pi]; 0 for the zero vector.
double azimuthOf(const Eigen::Vector3d& direction);
/// Elevation of a world direction above the xy plane, in [-pi/2, pi/2]; 0 for the zero vector.
double pitchOf(const Eigen::Vector3d& direction);

struct Panorama {
    cv::Mat rgb;  ///< CV_8UC3, RGB, layout.height rows x layout.width columns
    PanoramaLayout layout;
    /// The band of rows [coveredTop, coveredBottom) around the horizon in which some image sees
    /// every pixel (stitchPanorama); the whole height when nothing is known.
    int coveredTop = 0, coveredBottom = -1;

    /// Continuous pixel (x, y) of a world direction of any non-zero length. x is wrapped into
    /// [0, width); y falls outside [0, height) when the pitch is outside the window.
    Eigen::Vector2d pixelOf(const Eigen::Vector3d& direction) const;
    /// Unit world direction at continuous pixel (x, y); x may lie outside [0, width) (it wraps).
    /// pixelOf(directionOf(x, y)) gives back (x, y) for x in [0, width), y in [0, height).
    Eigen::Vector3d directionOf(double x, double y) const;
};

/// Each output pixel samples (bilinear, edges clamped) the image whose optical axis is closest to
/// the pixel's ray among the images that see the ray inside their frame (u in [0, width), v in
/// [0, height) in camera.h's continuous pixel coordinates); ties go to the earlier image. Pixels
/// that no image sees are black. Deterministic and independent of `threads` (0 = all cores).
/// Throws UsageError for an empty list, an image that is not a non-empty CV_8UC3 one, intrinsics
/// that disagree with the image's size or have fx, fy <= 0, a camera rotation that is singular or
/// not finite, and a layout with width or height < 1, pitchMax <= pitchMin or a pitch outside
/// [-pi/2, pi/2].
Panorama stitchPanorama(const std::vector<PanoramaImage>& images, const PanoramaLayout& layout = {},
                        int threads = 0);

/// The panorama cut to its covered band (no black gaps between the tilted cameras above and
/// below): its rows and a layout whose pitch window is that band's, so pixelOf and directionOf
/// still agree with what is shown. The panorama itself when the band is the whole height or
/// unknown, or when no row around the horizon is covered.
Panorama coveredBand(const Panorama& panorama);

}  // namespace proreff
