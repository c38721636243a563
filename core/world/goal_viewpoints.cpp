#include "core/world/goal_viewpoints.h"

#include <algorithm>
#include <mutex>

#include "core/errors.h"
#include "core/matterport/camera_conf.h"
#include "core/matterport/images.h"
#include "core/util/parallel.h"
#include "core/world/box_goals.h"
#include "core/world/floors.h"

namespace proreff {

namespace fs = std::filesystem;

namespace {

fs::path instanceDirOf(const fs::path& root, const std::string& scan) {
    return root / scan / "synth_instance_images";
}

std::vector<std::vector<int>> byInstances(const fs::path& root, const std::string& scan,
                                          const std::vector<Viewpoint>& viewpoints,
                                          const House& house, const GoalOptions& options) {
    const fs::path instanceDir = instanceDirOf(root, scan);
    if (!fs::is_directory(instanceDir))
        throw DataError(instanceDir.string(),
                        "no instance images (goals from instances need SynthHouse data; "
                        "use the box rule for other data)");
    const CameraConf conf = readCameraConf(cameraConfPath(root, scan));
    std::vector<std::vector<int>> goals(house.objects.size());
    std::mutex mutex;
    parallelFor(
        viewpoints.size(),
        [&](size_t v) {
            if (!viewpoints[v].included) return;
            std::vector<int> pixels(house.objects.size() + 1, 0);  // best image per object
            int threshold = 1;  // minPixelShare of one image, in pixels
            for (const ConfImage* image : conf.imagesOf(viewpoints[v].id)) {
                const cv::Mat depth = readDepthImage(
                    depthImagePath(root, scan, image->pano, image->camera, image->yaw));
                const cv::Mat ids = readInstanceImage(
                    instanceImagePath(root, scan, image->pano, image->camera, image->yaw),
                    depth.size());
                std::vector<int> here(pixels.size(), 0);
                for (int r = 0; r < ids.rows; ++r) {
                    const auto* id = ids.ptr<uint16_t>(r);
                    const auto* d = depth.ptr<float>(r);
                    for (int c = 0; c < ids.cols; ++c) {
                        if (id[c] >= here.size())
                            throw DataError(instanceImagePath(root, scan, image->pano,
                                                              image->camera, image->yaw)
                                                .string(),
                                            "instance id " + std::to_string(id[c]) +
                                                " has no object in the .house file");
                        if (id[c] != 0 && d[c] > 0 && d[c] <= options.maxDistance) ++here[id[c]];
                    }
                }
                threshold = std::max(1, int(options.minPixelShare * ids.rows * ids.cols + 0.5));
                for (size_t k = 0; k < here.size(); ++k) pixels[k] = std::max(pixels[k], here[k]);
            }
            std::lock_guard lock(mutex);
            for (size_t k = 1; k < pixels.size(); ++k)
                if (pixels[k] >= threshold) goals[k - 1].push_back(int(v));
        },
        options.threads);
    for (auto& g : goals) std::sort(g.begin(), g.end());
    return goals;
}

/// The viewpoints of the object's level within maxDistance of its centre (no occlusion test).
std::vector<std::vector<int>> byDistance(const std::vector<Viewpoint>& viewpoints,
                                         const House& house, double maxDistance) {
    const std::vector<int> floors = floorsFromHouse(viewpoints, house);
    const std::vector<int> order = levelOrder(house);  // floor k is house.levels[order[k]]
    std::vector<std::vector<int>> goals(house.objects.size());
    for (size_t o = 0; o < house.objects.size(); ++o) {
        const HouseObject& obj = house.objects[o];
        int floor = -1;
        if (obj.region >= 0) {
            const int level = house.regions[size_t(obj.region)].level;
            for (size_t k = 0; k < order.size(); ++k)
                if (house.levels[size_t(order[k])].index == level) floor = int(k);
        }
        for (size_t v = 0; v < viewpoints.size(); ++v) {
            if (!viewpoints[v].included || (floor >= 0 && floors[v] != floor)) continue;
            if ((viewpoints[v].position() - obj.center).norm() <= maxDistance)
                goals[o].push_back(int(v));
        }
    }
    return goals;
}

}  // namespace

const char* goalSourceName(GoalSource source) {
    switch (source) {
        case GoalSource::Auto:
            return "auto";
        case GoalSource::Instances:
            return "instances";
        case GoalSource::Boxes:
            return "boxes";
        case GoalSource::Distance:
            return "distance";
    }
    return "?";
}

std::vector<std::string> goalSourceNames() {
    return {goalSourceName(GoalSource::Auto), goalSourceName(GoalSource::Instances),
            goalSourceName(GoalSource::Boxes)};
}

GoalSource parseGoalSource(std::string_view name) {
    for (GoalSource s : {GoalSource::Auto, GoalSource::Instances, GoalSource::Boxes})
        if (name == goalSourceName(s)) return s;
    throw UsageError("unknown goal source '" + std::string(name) + "' (auto, instances, boxes)");
}

GoalSource resolvedGoalSource(const fs::path& root, const std::string& scan, GoalSource source) {
    if (source != GoalSource::Auto) return source;
    if (fs::is_directory(instanceDirOf(root, scan))) return GoalSource::Instances;
    return fs::exists(cameraConfPath(root, scan)) ? GoalSource::Boxes : GoalSource::Distance;
}

std::vector<std::vector<int>> goalViewpoints(const fs::path& root, const std::string& scan,
                                             const std::vector<Viewpoint>& viewpoints,
                                             const House& house, const GoalOptions& options) {
    switch (resolvedGoalSource(root, scan, options.source)) {
        case GoalSource::Instances:
            return byInstances(root, scan, viewpoints, house, options);
        case GoalSource::Distance:
            return byDistance(viewpoints, house, options.maxDistance);
        default:
            return boxGoalViewpoints(root, scan, viewpoints, house, options);
    }
}

}  // namespace proreff
