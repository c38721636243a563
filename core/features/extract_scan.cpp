#include "core/features/extract_scan.h"

#include <mutex>
#include <unordered_map>

#include "core/errors.h"
#include "core/features/feature_store.h"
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

uint64_t hashString(const std::string& s) {
    uint64_t h = 1469598103934665603ull;
    for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
    return h;
}

/// Instance id (object index + 1) -> what the stand-in encoders need to know.
std::vector<InstanceInfo> instanceInfos(const House& house, const std::string& scan) {
    std::vector<InstanceInfo> infos(house.objects.size() + 1);
    for (size_t i = 0; i < house.objects.size(); ++i) {
        const HouseObject& o = house.objects[i];
        InstanceInfo& info = infos[i + 1];
        if (o.category >= 0) info.category = house.categories[size_t(o.category)].name;
        if (o.region >= 0) info.room = house.regions[size_t(o.region)].label;
        info.seed = static_cast<uint32_t>(hashString(scan) ^ (0x9e3779b97f4a7c15ull * (i + 1)));
    }
    return infos;
}

struct ImageJob {
    const ConfImage* image;
    int viewpoint;
    int camera;  // rig index: camera * 6 + yaw
};

}  // namespace

size_t countScanImages(const fs::path& root, const std::string& scan) {
    return readCameraConf(cameraConfPath(root, scan)).images.size();
}

ExtractResult extractScan(const fs::path& root, const std::string& scan, const Encoder& encoder,
                          const std::function<void()>& onImage, int threads) {
    const std::vector<Viewpoint> viewpoints = readConnectivity(connectivityPath(root, scan));
    const CameraConf conf = readCameraConf(cameraConfPath(root, scan));
    std::vector<InstanceInfo> infos;
    if (encoder.readsInstances()) infos = instanceInfos(readHouseFile(houseFilePath(root, scan)), scan);

    FeatureMeta meta;
    meta.encoder = encoder.name();
    meta.dim = encoder.dim();
    meta.gridRows = encoder.gridRows();
    meta.gridCols = encoder.gridCols();
    for (const Viewpoint& v : viewpoints) meta.viewpoints.push_back(v.id);
    FeatureCloudWriter writer(featureDir(root, scan, encoder.name()), meta);

    ExtractResult result;
    std::mutex progressMutex;
    for (size_t v = 0; v < viewpoints.size(); ++v) {
        std::vector<ImageJob> jobs;
        for (const ConfImage* image : conf.imagesOf(viewpoints[v].id))
            jobs.push_back({image, int(v), image->camera * 6 + image->yaw});
        if (jobs.empty()) continue;  // a viewpoint without images (real data: excluded ones)
        std::vector<FeatureCloud> parts(jobs.size());
        parallelFor(jobs.size(), [&](size_t j) {
            const ConfImage& image = *jobs[j].image;
            const fs::path depthPath =
                depthImagePath(root, scan, image.pano, image.camera, image.yaw);
            const cv::Mat depth = readDepthImage(depthPath);
            EncoderInput input;
            input.viewSeed = hashString(scan + image.pano) * 31 + uint64_t(jobs[j].camera);
            if (encoder.readsInstances()) {
                input.instance = readInstanceImage(
                    instanceImagePath(root, scan, image.pano, image.camera, image.yaw),
                    depth.size());
                input.instances = &infos;
            } else {
                input.rgb = readColorImage(
                    colorImagePath(root, scan, image.pano, image.camera, image.yaw));
            }
            const PatchGrid grid = encoder.encode(input);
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
        }, threads);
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
