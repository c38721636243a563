#include "core/features/extract_scan.h"

#include <fmt/core.h>

#include <cmath>
#include <mutex>
#include <unordered_map>

#include "core/errors.h"
#include "core/features/encoder_role.h"
#include "core/features/feature_store.h"
#include "core/features/instance_infos.h"
#include "core/features/unproject.h"
#include "core/matterport/camera_conf.h"
#include "core/matterport/house_file.h"
#include "core/matterport/images.h"
#include "core/util/parallel.h"
#include "core/world/connectivity.h"
#include "core/world/data_folder.h"

namespace proreff {

namespace fs = std::filesystem;

namespace {

struct ImageJob {
    const ConfImage* image;
    int viewpoint;
    int camera;  // rig index: camera * 6 + yaw
};

/// Throws DataError when a depth image and the image read beside it differ in size, naming the
/// one whose size fits the camera's principal point worse (the other is taken to be intact).
void requireSameSize(const fs::path& depthPath, cv::Size depth, const fs::path& otherPath,
                     cv::Size other, const Intrinsics& k) {
    if (depth == other) return;
    const auto misfit = [&](cv::Size s) {
        return std::abs(s.width - 2 * k.cx) + std::abs(s.height - 2 * k.cy);
    };
    const bool depthWrong = misfit(depth) >= misfit(other);
    const fs::path& culprit = depthWrong ? depthPath : otherPath;
    const fs::path& intact = depthWrong ? otherPath : depthPath;
    const cv::Size bad = depthWrong ? depth : other, good = depthWrong ? other : depth;
    throw DataError(culprit.string(),
                    fmt::format("image is {}x{}, but {} beside it is {}x{} (the camera's "
                                "principal point ({:g}, {:g}) fits {}x{})",
                                bad.width, bad.height, intact.filename().string(), good.width,
                                good.height, k.cx, k.cy, good.width, good.height));
}

}  // namespace

size_t countScanImages(const fs::path& root, const std::string& scan) {
    return readCameraConf(cameraConfPath(root, scan)).images.size();
}

ExtractResult extractScan(const fs::path& root, const std::string& scan, const Encoder& encoder,
                          const std::function<void()>& onImage, int threads,
                          const std::string& role) {
    const std::vector<Viewpoint> viewpoints = readConnectivity(connectivityPath(root, scan));
    const CameraConf conf = readCameraConf(cameraConfPath(root, scan));
    std::vector<InstanceInfo> infos;
    if (encoder.readsInstances())
        infos = instanceInfos(readHouseFile(houseFilePath(root, scan)), scan);

    FeatureMeta meta;
    meta.role = roleOf(role.empty() ? encoder.name() : role);
    if (meta.role.empty())
        throw UsageError("extract: say which role the " + encoder.name() +
                         " cloud fills (dino, clip)");
    meta.encoder = encoder.name();
    meta.encoderFingerprint = encoder.fingerprint();
    meta.dim = encoder.dim();
    meta.gridRows = encoder.gridRows();
    meta.gridCols = encoder.gridCols();
    for (const Viewpoint& v : viewpoints) meta.viewpoints.push_back(v.id);
    FeatureCloudWriter writer(roleFeatureDir(root, scan, meta.role), meta);

    ExtractResult result;
    std::mutex progressMutex;
    for (size_t v = 0; v < viewpoints.size(); ++v) {
        std::vector<ImageJob> jobs;
        for (const ConfImage* image : conf.imagesOf(viewpoints[v].id))
            jobs.push_back({image, int(v), image->camera * 6 + image->yaw});
        if (jobs.empty()) continue;  // a viewpoint without images (real data: excluded ones)
        std::vector<FeatureCloud> parts(jobs.size());
        parallelFor(
            jobs.size(),
            [&](size_t j) {
                const ConfImage& image = *jobs[j].image;
                const fs::path depthPath =
                    depthImagePath(root, scan, image.pano, image.camera, image.yaw);
                const cv::Mat depth = readDepthImage(depthPath);
                EncoderInput input;
                input.viewSeed = viewSeed(scan, image.pano, jobs[j].camera);
                if (encoder.readsInstances()) {
                    const fs::path instancePath =
                        instanceImagePath(root, scan, image.pano, image.camera, image.yaw);
                    input.instance = readInstanceImage(instancePath);
                    requireSameSize(depthPath, depth.size(), instancePath, input.instance.size(),
                                    image.intrinsics);
                    input.instances = &infos;
                } else {
                    input.rgb = readColorImage(
                        colorImagePath(root, scan, image.pano, image.camera, image.yaw));
                }
                PatchGrid grid;
                try {
                    grid = encoder.encode(input);
                } catch (const DataError& e) {  // name the image the encoder could not read
                    const fs::path source =
                        encoder.readsInstances()
                            ? instanceImagePath(root, scan, image.pano, image.camera, image.yaw)
                            : colorImagePath(root, scan, image.pano, image.camera, image.yaw);
                    throw DataError(source.string(), e.problem());
                }
                CameraView cam{image.intrinsics, image.camToWorld};
                cam.intrinsics.width = depth.cols;
                cam.intrinsics.height = depth.rows;
                const auto points =
                    unprojectPatches(depth, cam, grid.rows, grid.cols, depthPath.string());
                addImage(parts[j], grid, points, jobs[j].viewpoint, jobs[j].camera);
                if (onImage) {
                    std::lock_guard lock(progressMutex);
                    onImage();
                }
            },
            threads);
        for (const FeatureCloud& part : parts) {
            writer.append(part);
            result.points += part.size();
        }
        result.images += jobs.size();
        ++result.viewpoints;
    }
    writer.finish();
    return result;
}

}  // namespace proreff
