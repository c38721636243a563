#include "core/world/box_goals.h"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>

#include "core/errors.h"
#include "core/matterport/camera_conf.h"
#include "core/matterport/images.h"
#include "core/util/parallel.h"

namespace proreff {

namespace fs = std::filesystem;

namespace {

/// An object's box with unit axes; `valid` is false for a degenerate one.
struct Box {
    Eigen::Vector3d center = Eigen::Vector3d::Zero();
    Eigen::Vector3d axes[3];
    double radii[3] = {0, 0, 0};
    bool valid = false;
};

Box boxOf(const HouseObject& o) {
    Box b;
    b.center = o.center;
    const double n0 = o.axis0.norm(), n1 = o.axis1.norm();
    if (!o.center.allFinite() || !o.radii.allFinite() || !std::isfinite(n0) || !std::isfinite(n1) ||
        n0 < 1e-9 || n1 < 1e-9 || (o.radii.array() < 0).any())
        return b;
    b.axes[0] = o.axis0 / n0;
    b.axes[1] = o.axis1 / n1;
    const Eigen::Vector3d a2 = b.axes[0].cross(b.axes[1]);
    if (a2.norm() < 1e-6) return b;
    b.axes[2] = a2.normalized();
    for (int i = 0; i < 3; ++i) b.radii[i] = o.radii[i];
    b.valid = true;
    return b;
}

/// One depth image with its camera: the world-to-camera rotation and the camera centre.
struct Frame {
    const cv::Mat& depth;
    const Intrinsics& k;
    Eigen::Matrix3d worldToCam;
    Eigen::Vector3d origin;

    Frame(const cv::Mat& d, const CameraView& cam)
        : depth(d),
          k(cam.intrinsics),
          worldToCam(cam.camToWorld.topLeftCorner<3, 3>().transpose()),
          origin(cam.camToWorld.topRightCorner<3, 1>()) {}
};

/// Box parts nearer the camera plane than this (metres) are not searched: a pixel whose ray
/// leaves the box within 1 mm of the camera is not counted.
constexpr double kNearDepth = 1e-3;

/// The pixels of `frame` showing `box` (the header's rule), counting stops at `stopAt`.
int countBoxPixels(const Frame& frame, const Box& box, double maxDistance, int stopAt) {
    if (!box.valid) return 0;
    const Intrinsics& k = frame.k;
    const int width = frame.depth.cols, height = frame.depth.rows;

    // The part of the box whose axial depths lie in [kNearDepth, far] (far: the deepest box
    // point a counted pixel can see) is a convex polytope: its vertices are the corners inside
    // that slab and the crossings of the box's 12 edges with its two planes. Every counted pixel's
    // ray meets it, so its vertices bound the pixels to visit (their depths and image rectangle).
    // (A ray's axial length per metre is <= 1, so boxSlack(d) bounds the slack in axial depth.)
    const double far = maxDistance + boxSlack(maxDistance);
    Eigen::Vector3d corners[8];
    for (int s = 0; s < 8; ++s) {
        Eigen::Vector3d corner = box.center;
        for (int i = 0; i < 3; ++i)
            corner += ((s >> i) & 1 ? 1.0 : -1.0) * box.radii[i] * box.axes[i];
        corners[s] = frame.worldToCam * (corner - frame.origin);  // depth = -z
    }
    double minDepth = std::numeric_limits<double>::infinity(), maxDepth = -minDepth;
    double umin = minDepth, umax = -minDepth, vmin = minDepth, vmax = -minDepth;
    const auto add = [&](const Eigen::Vector3d& pc) {
        const double depth = -pc.z();
        minDepth = std::min(minDepth, depth);
        maxDepth = std::max(maxDepth, depth);
        const double u = k.cx + k.fx * pc.x() / depth, v = k.cy - k.fy * pc.y() / depth;
        umin = std::min(umin, u), umax = std::max(umax, u);
        vmin = std::min(vmin, v), vmax = std::max(vmax, v);
    };
    for (int s = 0; s < 8; ++s) {
        const double depth = -corners[s].z();
        if (depth >= kNearDepth && depth <= far) add(corners[s]);
        for (int i = 0; i < 3; ++i) {
            if ((s >> i) & 1) continue;
            const Eigen::Vector3d& other = corners[s | (1 << i)];
            const double otherDepth = -other.z();
            for (double plane : {kNearDepth, far})
                if ((depth - plane) * (otherDepth - plane) < 0)
                    add(corners[s] + (plane - depth) / (otherDepth - depth) * (other - corners[s]));
        }
    }
    if (!(minDepth <= maxDepth)) return 0;  // no part of the box in the slab
    // Pixel c's centre is c + 0.5; clamped before the casts (vertices far off the image).
    const auto lo = [](double x, int n) {
        return int(std::clamp(std::ceil(x - 0.5), -1.0, double(n)));
    };
    const auto hi = [](double x, int n) {
        return int(std::clamp(std::floor(x - 0.5), -1.0, double(n)));
    };
    const int c0 = std::max(0, lo(umin, width)), c1 = std::min(width - 1, hi(umax, width));
    const int r0 = std::max(0, lo(vmin, height)), r1 = std::min(height - 1, hi(vmax, height));
    if (c0 > c1 || r0 > r1) return 0;  // outside the image

    // Along the ray of pixel (u, v), parametrised by axial depth t, the box coordinate i is
    // p[i] + t q[i], q[i] = qu[i] u + qv[i] v + q0[i] (linear in the pixel).
    double p[3], qu[3], qv[3], q0[3];
    for (int i = 0; i < 3; ++i) {
        const Eigen::Vector3d b = frame.worldToCam * box.axes[i];  // axis in the camera frame
        p[i] = (frame.origin - box.center).dot(box.axes[i]);
        qu[i] = b.x() / k.fx;
        qv[i] = -b.y() / k.fy;
        q0[i] = -b.x() * k.cx / k.fx + b.y() * k.cy / k.fy - b.z();
    }
    int count = 0;
    for (int r = r0; r <= r1; ++r) {
        const float* row = frame.depth.ptr<float>(r);
        const double v = r + 0.5;
        for (int c = c0; c <= c1; ++c) {
            const double d = row[c];
            if (!(d > 0) || !(d <= maxDistance)) continue;  // no reading (or NaN), too far
            // A counted pixel's ray meets the polytope within [d - bound, d + bound].
            const double bound = boxSlack(d);
            if (d + bound < minDepth || d - bound > maxDepth) continue;
            const double u = c + 0.5;
            double tin = -std::numeric_limits<double>::infinity(), tout = -tin;
            bool meets = true;
            for (int i = 0; i < 3 && meets; ++i) {
                const double q = qu[i] * u + qv[i] * v + q0[i];
                if (std::abs(q) < 1e-12) {  // parallel to the slab of axis i
                    meets = std::abs(p[i]) <= box.radii[i];
                    continue;
                }
                double t1 = (-box.radii[i] - p[i]) / q, t2 = (box.radii[i] - p[i]) / q;
                if (t1 > t2) std::swap(t1, t2);
                tin = std::max(tin, t1);
                tout = std::min(tout, t2);
                meets = tin <= tout;
            }
            if (!meets) continue;  // the ray misses the box
            // The slack along the ray in axial depth (the ray runs perAxial metres per axial
            // metre).
            const double x = (u - k.cx) / k.fx, y = (v - k.cy) / k.fy;
            const double perAxial = std::sqrt(1 + x * x + y * y);
            const double tol = boxSlack(d * perAxial) / perAxial;
            if (d >= tin - tol && d <= tout + tol && ++count >= stopAt) return count;
        }
    }
    return count;
}

int pixelThreshold(double minPixelShare, const cv::Mat& image) {
    return std::max(1, int(minPixelShare * image.rows * image.cols + 0.5));
}

}  // namespace

std::vector<int> boxPixelCounts(const cv::Mat& depthMetres, const CameraView& cam,
                                const std::vector<HouseObject>& objects, double maxDistance,
                                const std::string& source) {
    if (depthMetres.empty() || depthMetres.type() != CV_32FC1)
        throw DataError(source, "expected a CV_32FC1 depth image in metres");
    if (cam.intrinsics.width != depthMetres.cols || cam.intrinsics.height != depthMetres.rows)
        throw DataError(
            source, fmt::format("image is {}x{} but the intrinsics are for {}x{}", depthMetres.cols,
                                depthMetres.rows, cam.intrinsics.width, cam.intrinsics.height));
    const Frame frame(depthMetres, cam);
    std::vector<int> counts(objects.size(), 0);
    for (size_t o = 0; o < objects.size(); ++o)
        counts[o] =
            countBoxPixels(frame, boxOf(objects[o]), maxDistance, std::numeric_limits<int>::max());
    return counts;
}

std::vector<std::vector<int>> boxGoalViewpoints(const fs::path& root, const std::string& scan,
                                                const std::vector<Viewpoint>& viewpoints,
                                                const House& house, const GoalOptions& options) {
    const CameraConf conf = readCameraConf(cameraConfPath(root, scan));
    std::vector<Box> boxes;
    for (const HouseObject& o : house.objects) boxes.push_back(boxOf(o));
    std::vector<std::vector<int>> goals(house.objects.size());
    std::mutex mutex;
    parallelFor(
        viewpoints.size(),
        [&](size_t v) {
            if (!viewpoints[v].included) return;
            std::vector<char> goal(boxes.size(), 0);
            for (const ConfImage* image : conf.imagesOf(viewpoints[v].id)) {
                const cv::Mat depth = readDepthImage(
                    depthImagePath(root, scan, image->pano, image->camera, image->yaw));
                CameraView cam{image->intrinsics, image->camToWorld};
                cam.intrinsics.width = depth.cols;
                cam.intrinsics.height = depth.rows;
                const Frame frame(depth, cam);
                const int threshold = pixelThreshold(options.minPixelShare, depth);
                for (size_t o = 0; o < boxes.size(); ++o)
                    if (!goal[o] && countBoxPixels(frame, boxes[o], options.maxDistance,
                                                   threshold) >= threshold)
                        goal[o] = 1;
            }
            std::lock_guard lock(mutex);
            for (size_t o = 0; o < boxes.size(); ++o)
                if (goal[o]) goals[o].push_back(int(v));
        },
        options.threads);
    for (auto& g : goals) std::sort(g.begin(), g.end());
    return goals;
}

}  // namespace proreff
