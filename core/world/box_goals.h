#pragma once
// The box rule for goal viewpoints (GoalSource::Boxes in core/world/goal_viewpoints.h): goals from
// the .house object boxes and the depth images, for data without instance images (real
// Matterport3D).
//
// A pixel shows an object's box, visible and unoccluded, when the ray through the pixel centre
// (the .conf camera of core/geometry/camera.h, intrinsics sized to the depth image, as
// core/features/unproject.h uses it) enters the oriented box (HouseObject: center, axis0, axis1,
// radii = half extents along axis0, axis1, axis0 x axis1) and the depth image's value d there
// lies in the box's entry/exit interval along the ray, widened at both ends by boxSlack (metres
// along the ray), and 0 < d <= maxDistance (d is axial depth, the depth images' unit). A closer
// surface (a wall, another object) occludes the box: its depth falls before the entry. Depth 0 (no
// reading) or non-finite never counts. A viewpoint is a goal of an object when at least one of its
// rig images has at least max(1, round(minPixelShare x image pixels)) such pixels: the threshold of
// the instance rule.
#include <filesystem>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "core/geometry/camera.h"
#include "core/matterport/house.h"
#include "core/world/goal_viewpoints.h"
#include "core/world/viewpoint.h"

namespace proreff {

/// The slack at each end of the box's interval along a ray, in metres along the ray, for a depth
/// point `distance` metres from the camera: 5 cm plus 2% of the distance (the depth images' noise
/// and quantisation, surfaces lying on the box's faces). Measured along the ray, not in axial
/// depth, so that it is the same at the image's rim as at its centre: a surface more than 10 cm
/// in front of the box along the ray hides it wherever that surface is within 2.5 m of the camera.
constexpr double kBoxSlackMetres = 0.05;
constexpr double kBoxSlackShare = 0.02;
inline double boxSlack(double distance) {
    return kBoxSlackMetres + kBoxSlackShare * distance;
}

/// Per object of `objects`, the pixels of one depth image that show its box visible and
/// unoccluded within `maxDistance` (rule above). `depthMetres` is CV_32FC1 axial depth in metres;
/// `cam.intrinsics` must have its size. Only the image rectangle of the box's part at axial depths
/// 1 mm .. maxDistance + tolerance is visited (a ray leaving the box within 1 mm of the camera is
/// not counted); an object behind the camera, outside the image or farther counts 0, and so does
/// a degenerate box (a non-finite number, a negative extent, a zero axis, axis0 parallel to
/// axis1; a zero extent is a flat box and may count). Throws DataError naming `source` for a
/// wrong image type or size.
std::vector<int> boxPixelCounts(const cv::Mat& depthMetres, const CameraView& cam,
                                const std::vector<HouseObject>& objects, double maxDistance,
                                const std::string& source = "depth image");

/// Per .house object (index), the sorted indices (into `viewpoints`) of its goal viewpoints by the
/// box rule, reading DATA/<scan>'s .conf and depth images (options.threads workers, one
/// viewpoint at a time; maxDistance and minPixelShare as above; options.source is not read).
/// Viewpoints that are not `included` or have no rig images in the .conf are no goals. Throws
/// DataError naming a missing or unreadable .conf or depth image.
std::vector<std::vector<int>> boxGoalViewpoints(const std::filesystem::path& root,
                                                const std::string& scan,
                                                const std::vector<Viewpoint>& viewpoints,
                                                const House& house, const GoalOptions& options);

}  // namespace proreff
