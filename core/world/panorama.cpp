#include "core/world/panorama.h"

#include <fmt/format.h>

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/errors.h"
#include "core/matterport/camera_conf.h"
#include "core/matterport/images.h"
#include "core/util/parallel.h"

namespace proreff {
namespace {

constexpr double kTwoPi = 2.0 * M_PI;
constexpr int kRowsPerTask = 8;
constexpr int kBlockCols = 32;
// Slack on the frame's cone test, so that a camera rotation that is orthonormal only to the
// .conf's 1e-3 never drops a ray that projects inside the frame.
constexpr double kConeSlack = 1e-2;

// One image ready for sampling. right/up/back are the rows of the inverse camera rotation (a world
// direction d is (right.d, up.d, back.d) in the camera frame); axis is the unit optical axis in
// the world; no ray whose cosine to the axis is below minCos falls inside the frame.
struct Projector {
    Eigen::Vector3d right, up, back, axis;
    double minCos = -1;
    double fx = 0, fy = 0, cx = 0, cy = 0;
    int width = 0, height = 0;
    const cv::Mat* rgb = nullptr;
};

Projector prepare(const PanoramaImage& image, size_t index) {
    const auto fail = [&](const std::string& what) {
        throw UsageError(fmt::format("stitchPanorama: image {} {}", index, what));
    };
    const Intrinsics& k = image.camera.intrinsics;
    if (image.rgb.empty() || image.rgb.type() != CV_8UC3) fail("is not a non-empty CV_8UC3 image");
    if (k.width != image.rgb.cols || k.height != image.rgb.rows)
        fail(fmt::format("is {}x{} but its intrinsics say {}x{}", image.rgb.cols, image.rgb.rows,
                         k.width, k.height));
    if (!(k.fx > 0 && k.fy > 0 && std::isfinite(k.fx) && std::isfinite(k.fy) &&
          std::isfinite(k.cx) && std::isfinite(k.cy)))
        fail("has intrinsics with fx, fy <= 0 or not finite");
    const Eigen::Matrix3d rotation = image.camera.camToWorld.topLeftCorner<3, 3>();
    if (!rotation.allFinite() || std::abs(rotation.determinant()) < 1e-9)
        fail("has a singular or non-finite camera rotation");

    const Eigen::Matrix3d inverse = rotation.inverse();
    Projector p;
    p.right = inverse.row(0).transpose();
    p.up = inverse.row(1).transpose();
    p.back = inverse.row(2).transpose();
    p.axis = -rotation.col(2).normalized();
    p.fx = k.fx;
    p.fy = k.fy;
    p.cx = k.cx;
    p.cy = k.cy;
    p.width = k.width;
    p.height = k.height;
    p.rgb = &image.rgb;
    // The ray farthest from the principal point's ray passes through a corner of the frame.
    double widest = 0;
    for (const double u : {0.0, double(k.width)})
        for (const double v : {0.0, double(k.height)})
            widest = std::max(widest, std::hypot((u - k.cx) / k.fx, (v - k.cy) / k.fy));
    p.minCos = 1.0 / std::sqrt(1.0 + widest * widest) - kConeSlack;
    return p;
}

void checkLayout(const PanoramaLayout& layout) {
    if (layout.width < 1 || layout.height < 1)
        throw UsageError(fmt::format("stitchPanorama: panorama size {}x{}, expected at least 1x1",
                                     layout.width, layout.height));
    if (!(layout.pitchMax > layout.pitchMin && layout.pitchMax <= M_PI / 2 &&
          layout.pitchMin >= -M_PI / 2))
        throw UsageError(fmt::format(
            "stitchPanorama: pitch window [{}, {}] rad, expected -pi/2 <= pitchMin < pitchMax <= "
            "pi/2",
            layout.pitchMin, layout.pitchMax));
}

// An image that may see some ray of a run of pixels along a row: its cosine to the axis is
// kx cos(azimuth) + ky sin(azimuth) + kz there.
struct Candidate {
    const Projector* cam;
    double kx, ky, kz, minCos, cosine;
};

// Bilinear colour of `p`'s image at continuous pixel (u, v), edges clamped.
void sample(const Projector& p, double u, double v, uchar* out) {
    const double su = std::clamp(u - 0.5, 0.0, p.width - 1.0);
    const double sv = std::clamp(v - 0.5, 0.0, p.height - 1.0);
    const int x0 = static_cast<int>(su), y0 = static_cast<int>(sv);
    const int x1 = std::min(x0 + 1, p.width - 1), y1 = std::min(y0 + 1, p.height - 1);
    const double ax = su - x0, ay = sv - y0;
    const uchar* top = p.rgb->ptr<uchar>(y0);
    const uchar* bottom = p.rgb->ptr<uchar>(y1);
    for (int ch = 0; ch < 3; ++ch) {
        const double t = top[3 * x0 + ch] + ax * (top[3 * x1 + ch] - top[3 * x0 + ch]);
        const double b = bottom[3 * x0 + ch] + ax * (bottom[3 * x1 + ch] - bottom[3 * x0 + ch]);
        out[ch] = static_cast<uchar>(t + ay * (b - t) + 0.5);
    }
}

// Samples `p`'s image along unit world direction d into `out`; false when d is outside the frame.
bool sampleRay(const Projector& p, const Eigen::Vector3d& d, uchar* out) {
    const double depth = -p.back.dot(d);
    if (depth <= 1e-9) return false;
    const double u = p.cx + p.fx * p.right.dot(d) / depth;
    const double v = p.cy - p.fy * p.up.dot(d) / depth;
    if (!(u >= 0 && u < p.width && v >= 0 && v < p.height)) return false;
    sample(p, u, v, out);
    return true;
}

}  // namespace

double azimuthOf(const Eigen::Vector3d& direction) {
    return std::atan2(direction.y(), direction.x());
}

double pitchOf(const Eigen::Vector3d& direction) {
    return std::atan2(direction.z(), std::hypot(direction.x(), direction.y()));
}

Eigen::Vector2d Panorama::pixelOf(const Eigen::Vector3d& direction) const {
    double x = (M_PI - azimuthOf(direction)) / kTwoPi * layout.width;
    if (x >= layout.width) x -= layout.width;
    const double y = (layout.pitchMax - pitchOf(direction)) / (layout.pitchMax - layout.pitchMin) *
                     layout.height;
    return {x, y};
}

Eigen::Vector3d Panorama::directionOf(double x, double y) const {
    const double azimuth = M_PI - x / layout.width * kTwoPi;
    const double pitch = layout.pitchMax - y / layout.height * (layout.pitchMax - layout.pitchMin);
    return {std::cos(pitch) * std::cos(azimuth), std::cos(pitch) * std::sin(azimuth),
            std::sin(pitch)};
}

std::vector<PanoramaImage> readPanoramaImages(const std::filesystem::path& root,
                                              const std::string& scan, const std::string& pano,
                                              int threads) {
    const std::filesystem::path confPath = cameraConfPath(root, scan);
    const CameraConf conf = readCameraConf(confPath);
    const std::vector<const ConfImage*> entries = conf.imagesOf(pano);
    if (entries.empty())
        throw DataError(confPath.string(), fmt::format("no images of viewpoint '{}'", pano));
    std::vector<PanoramaImage> images(entries.size());
    parallelFor(
        entries.size(),
        [&](size_t i) {
            const ConfImage& entry = *entries[i];
            PanoramaImage& image = images[i];
            image.rgb =
                readColorImage(colorImagePath(root, scan, entry.pano, entry.camera, entry.yaw));
            image.camera = {entry.intrinsics, entry.camToWorld};
            image.camera.intrinsics.width = image.rgb.cols;
            image.camera.intrinsics.height = image.rgb.rows;
        },
        threads);
    return images;
}

Panorama stitchPanorama(const std::vector<PanoramaImage>& images, const PanoramaLayout& layout,
                        int threads) {
    if (images.empty()) throw UsageError("stitchPanorama: no images");
    checkLayout(layout);
    std::vector<Projector> cams;
    cams.reserve(images.size());
    for (size_t i = 0; i < images.size(); ++i) cams.push_back(prepare(images[i], i));

    Panorama pano;
    pano.layout = layout;
    pano.rgb = cv::Mat::zeros(layout.height, layout.width, CV_8UC3);

    std::vector<double> cosAzimuth(layout.width), sinAzimuth(layout.width);
    for (int c = 0; c < layout.width; ++c) {
        const double azimuth = M_PI - (c + 0.5) / layout.width * kTwoPi;
        cosAzimuth[c] = std::cos(azimuth);
        sinAzimuth[c] = std::sin(azimuth);
    }

    // Columns go in blocks; an image is a candidate for a block only when its frame's cone,
    // widened by the block's angular radius, holds the block's central ray.
    const int blockCols = std::min(kBlockCols, layout.width);
    const double blockRadius = 0.5 * blockCols * kTwoPi / layout.width;
    std::vector<double> blockMinCos(cams.size());
    for (size_t i = 0; i < cams.size(); ++i)
        blockMinCos[i] = std::cos(
            std::min(M_PI, std::acos(std::clamp(cams[i].minCos, -1.0, 1.0)) + blockRadius));

    const size_t tasks = (static_cast<size_t>(layout.height) + kRowsPerTask - 1) / kRowsPerTask;
    std::vector<uint8_t> rowSeen(size_t(layout.height), 1);  // every pixel of the row sampled
    parallelFor(
        tasks,
        [&](size_t task) {
            std::vector<Candidate> candidates;
            candidates.reserve(cams.size());
            const int rowEnd = std::min<int>(layout.height, int(task + 1) * kRowsPerTask);
            for (int r = int(task) * kRowsPerTask; r < rowEnd; ++r) {
                const double pitch = layout.pitchMax - (r + 0.5) / layout.height *
                                                           (layout.pitchMax - layout.pitchMin);
                const double cp = std::cos(pitch), sp = std::sin(pitch);
                for (int c0 = 0; c0 < layout.width; c0 += blockCols) {
                    const int c1 = std::min(layout.width, c0 + blockCols);
                    const double azimuth = M_PI - 0.5 * (c0 + c1) / layout.width * kTwoPi;
                    const Eigen::Vector3d centre(cp * std::cos(azimuth), cp * std::sin(azimuth),
                                                 sp);
                    candidates.clear();
                    for (size_t i = 0; i < cams.size(); ++i) {
                        if (cams[i].axis.dot(centre) < blockMinCos[i]) continue;
                        // Along a row, the cosine to the axis is kx cos(azimuth) + ky sin(azimuth)
                        // + kz.
                        candidates.push_back({&cams[i], cams[i].axis.x() * cp,
                                              cams[i].axis.y() * cp, cams[i].axis.z() * sp,
                                              cams[i].minCos, 0.0});
                    }
                    if (candidates.empty()) {
                        rowSeen[size_t(r)] = 0;
                        continue;
                    }
                    uchar* out = pano.rgb.ptr<uchar>(r) + 3 * c0;
                    for (int c = c0; c < c1; ++c, out += 3) {
                        const double ca = cosAzimuth[c], sa = sinAzimuth[c];
                        for (Candidate& k : candidates) k.cosine = k.kx * ca + k.ky * sa + k.kz;
                        const Eigen::Vector3d d(cp * ca, cp * sa, sp);
                        for (;;) {
                            Candidate* best = nullptr;
                            for (Candidate& k : candidates)
                                if (k.cosine >= k.minCos && (!best || k.cosine > best->cosine))
                                    best = &k;
                            if (!best) rowSeen[size_t(r)] = 0;
                            if (!best || sampleRay(*best->cam, d, out)) break;
                            best->cosine = -std::numeric_limits<double>::infinity();
                        }
                    }
                }
            }
        },
        threads);
    // The covered band: from the horizon's row (or the middle one) up and down while every pixel
    // of the row was sampled.
    const double horizon = layout.pitchMax / (layout.pitchMax - layout.pitchMin) * layout.height;
    const int mid = std::clamp(int(horizon), 0, layout.height - 1);
    if (rowSeen[size_t(mid)]) {
        pano.coveredTop = mid;
        pano.coveredBottom = mid + 1;
        while (pano.coveredTop > 0 && rowSeen[size_t(pano.coveredTop - 1)]) --pano.coveredTop;
        while (pano.coveredBottom < layout.height && rowSeen[size_t(pano.coveredBottom)])
            ++pano.coveredBottom;
    }
    return pano;
}

Panorama coveredBand(const Panorama& p) {
    const int h = p.layout.height;
    if (p.coveredBottom <= p.coveredTop || (p.coveredTop == 0 && p.coveredBottom >= h)) return p;
    Panorama out;
    out.rgb = p.rgb.rowRange(p.coveredTop, p.coveredBottom).clone();
    out.layout = p.layout;
    out.layout.height = p.coveredBottom - p.coveredTop;
    const double perRow = (p.layout.pitchMax - p.layout.pitchMin) / h;
    out.layout.pitchMax = p.layout.pitchMax - p.coveredTop * perRow;
    out.layout.pitchMin = p.layout.pitchMax - p.coveredBottom * perRow;
    out.coveredTop = 0;
    out.coveredBottom = out.layout.height;
    return out;
}

}  // namespace proreff
