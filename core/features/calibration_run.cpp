#include "core/features/calibration_run.h"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <mutex>
#include <thread>

#include "core/errors.h"
#include "core/features/instance_infos.h"
#include "core/features/look_alikes.h"
#include "core/matterport/camera_conf.h"
#include "core/matterport/house_file.h"
#include "core/matterport/images.h"
#include "core/util/parallel.h"
#include "core/world/data_folder.h"

namespace proreff {

namespace fs = std::filesystem;

namespace {

struct ScanData {
    std::string name;
    std::vector<InstanceInfo> infos;
    std::vector<bool> showsTarget;  ///< per instance id
    CameraConf conf;
};

struct ImageRef {
    size_t scan;
    size_t image;  ///< index into the scan's conf.images
};

fs::path instancePathOf(const fs::path& root, const ScanData& s, const ConfImage& im) {
    return instanceImagePath(root, s.name, im.pano, im.camera, im.yaw);
}

std::vector<std::string> chooseScans(const fs::path& root, const std::vector<std::string>& asked) {
    const DataFolder folder = openDataFolder(root);
    if (asked.empty()) return folder.scans;
    for (const std::string& scan : asked)
        if (std::find(folder.scans.begin(), folder.scans.end(), scan) == folder.scans.end())
            throw DataError(scanListPath(root).string(),
                            fmt::format("does not list the scan '{}'", scan));
    return asked;
}

bool imageShowsTarget(const cv::Mat& ids, const ScanData& s, const fs::path& path) {
    for (int r = 0; r < ids.rows; ++r) {
        const uint16_t* row = ids.ptr<uint16_t>(r);
        for (int c = 0; c < ids.cols; ++c) {
            if (row[c] >= s.showsTarget.size())
                throw DataError(
                    path.string(),
                    fmt::format("instance id {} has no object in the .house ({} objects)", row[c],
                                s.showsTarget.size() - 1));
            if (s.showsTarget[row[c]]) return true;
        }
    }
    return false;
}

EncoderInput readInput(const fs::path& root, const Encoder& encoder, const ScanData& s,
                       const ConfImage& im) {
    const fs::path path = instancePathOf(root, s, im);
    EncoderInput input;
    input.viewSeed = viewSeed(s.name, im.pano, im.camera * 6 + im.yaw);
    input.instance = readInstanceImage(path);
    input.instances = &s.infos;
    if (!encoder.readsInstances())
        input.rgb = readColorImage(colorImagePath(root, s.name, im.pano, im.camera, im.yaw),
                                   input.instance.size());
    return input;
}

/// The confusion table over whole spins (see CalibrationRunOptions::maxSpins).
std::vector<TargetConfusion> confusionOnSpins(const fs::path& root, const Encoder& encoder,
                                              const std::vector<ScanData>& scans,
                                              CalibrationRun& run,
                                              const CalibrationRunOptions& options) {
    struct Spin {
        size_t scan;
        std::vector<size_t> images;
    };
    std::vector<Spin> spins;
    for (size_t i = 0; i < scans.size(); ++i) {
        std::map<std::string, size_t> byPano;
        for (size_t k = 0; k < scans[i].conf.images.size(); ++k) {
            const auto [it, added] = byPano.emplace(scans[i].conf.images[k].pano, spins.size());
            if (added) spins.push_back({i, {}});
            spins[it->second].images.push_back(k);
        }
    }
    if (options.maxSpins > 0 && spins.size() > size_t(options.maxSpins)) {
        std::vector<Spin> sample;
        for (size_t i = 0; i < size_t(options.maxSpins); ++i)
            sample.push_back(spins[i * spins.size() / size_t(options.maxSpins)]);
        spins = std::move(sample);
    }
    std::vector<std::vector<bool>> present(scans.size());
    for (size_t i = 0; i < scans.size(); ++i)
        for (const std::string& target : run.targets) {
            bool has = false;
            for (size_t id = 1; id < scans[i].infos.size() && !has; ++id)
                has = normalizeCategoryName(scans[i].infos[id].category) == target;
            present[i].push_back(has);
        }
    size_t total = 0;
    for (const Spin& s : spins) total += s.images.size();
    ConfusionAccumulator acc(encoder, run.targets, options.confusion);
    std::mutex progressMutex;
    for (const Spin& spin : spins) {
        const ScanData& s = scans[spin.scan];
        std::vector<EncoderInput> inputs(spin.images.size());
        std::vector<PatchGrid> grids(spin.images.size());
        parallelFor(
            spin.images.size(),
            [&](size_t j) {
                inputs[j] = readInput(root, encoder, s, s.conf.images[spin.images[j]]);
                grids[j] = encoder.encode(inputs[j]);
                if (options.onImage) {
                    std::lock_guard lock(progressMutex);
                    options.onImage(total);
                }
            },
            options.threads);
        acc.addSpin(inputs, grids, present[spin.scan],
                    s.name + " viewpoint " + s.conf.images[spin.images.front()].pano);
        ++run.spinsEncoded;
    }
    return acc.results();
}

}  // namespace

CalibrationRun calibrateOnData(const fs::path& root, const Encoder& encoder,
                               const CalibrationRunOptions& options) {
    if (options.targetCategories.empty())
        throw UsageError("calibration needs candidate target categories");
    CalibrationRun run;
    run.scans = chooseScans(root, options.scans);

    std::vector<ScanData> scans(run.scans.size());
    std::vector<std::string> present;
    for (size_t i = 0; i < scans.size(); ++i) {
        ScanData& s = scans[i];
        s.name = run.scans[i];
        const House house = readHouseFile(houseFilePath(root, s.name));
        s.infos = instanceInfos(house, s.name);
        for (size_t id = 1; id < s.infos.size(); ++id)
            present.push_back(normalizeCategoryName(s.infos[id].category));
        s.conf = readCameraConf(cameraConfPath(root, s.name));
    }
    std::sort(present.begin(), present.end());
    for (const std::string& candidate : options.targetCategories) {
        const std::string name = normalizeCategoryName(candidate);
        if (std::binary_search(present.begin(), present.end(), name) &&
            std::find(run.targets.begin(), run.targets.end(), name) == run.targets.end())
            run.targets.push_back(name);
        if (options.maxTargets > 0 && run.targets.size() == options.maxTargets) break;
    }
    if (run.targets.empty())
        throw DataError(root.string(),
                        "no target category has an object in the scans' .house files");

    std::vector<ImageRef> all;
    for (size_t i = 0; i < scans.size(); ++i) {
        ScanData& s = scans[i];
        s.showsTarget.assign(s.infos.size(), false);
        for (size_t id = 1; id < s.infos.size(); ++id)
            s.showsTarget[id] =
                std::find(run.targets.begin(), run.targets.end(),
                          normalizeCategoryName(s.infos[id].category)) != run.targets.end();
        for (size_t k = 0; k < s.conf.images.size(); ++k) all.push_back({i, k});
    }
    run.imagesRead = all.size();

    std::vector<char> shows(all.size(), 0);
    parallelFor(
        all.size(),
        [&](size_t j) {
            const ScanData& s = scans[all[j].scan];
            const fs::path path = instancePathOf(root, s, s.conf.images[all[j].image]);
            shows[j] = imageShowsTarget(readInstanceImage(path), s, path) ? 1 : 0;
        },
        options.threads);
    std::vector<ImageRef> candidates;
    for (size_t j = 0; j < all.size(); ++j)
        if (shows[j]) candidates.push_back(all[j]);
    run.imagesWithTarget = candidates.size();
    if (candidates.empty())
        throw DataError(root.string(), "no rig image of the scans shows a target");

    std::vector<ImageRef> sample = candidates;
    if (options.maxImages > 0 && candidates.size() > options.maxImages) {
        sample.clear();
        for (size_t i = 0; i < options.maxImages; ++i)
            sample.push_back(candidates[i * candidates.size() / options.maxImages]);
    }

    std::vector<CalibrationAccumulator> accumulators;
    for (const std::string& target : run.targets) {
        CalibrationOptions calibration = options.calibration;
        for (const auto& [name, rooms] : options.targetRooms)
            if (normalizeCategoryName(name) == target && !rooms.empty())
                calibration.targetRooms = rooms;
        accumulators.emplace_back(encoder, target, calibration);
    }

    const size_t threads = options.threads > 0
                               ? size_t(options.threads)
                               : std::max<size_t>(1, std::thread::hardware_concurrency());
    const size_t chunk = std::max<size_t>(8, 2 * threads);
    std::mutex progressMutex;
    for (size_t begin = 0; begin < sample.size(); begin += chunk) {
        const size_t end = std::min(sample.size(), begin + chunk);
        std::vector<EncoderInput> inputs(end - begin);
        std::vector<PatchGrid> grids(end - begin);
        std::vector<std::string> sources(end - begin);
        parallelFor(
            end - begin,
            [&](size_t j) {
                const ScanData& s = scans[sample[begin + j].scan];
                const ConfImage& im = s.conf.images[sample[begin + j].image];
                inputs[j] = readInput(root, encoder, s, im);
                grids[j] = encoder.encode(inputs[j]);
                sources[j] = instancePathOf(root, s, im).string();
                if (options.onImage) {
                    std::lock_guard lock(progressMutex);
                    options.onImage(sample.size());
                }
            },
            options.threads);
        parallelFor(
            accumulators.size(),
            [&](size_t t) {
                for (size_t j = 0; j < inputs.size(); ++j)
                    accumulators[t].add(inputs[j], grids[j], sources[j]);
            },
            options.threads);
        run.imagesEncoded += end - begin;
    }

    for (const CalibrationAccumulator& acc : accumulators) run.perTarget.push_back(acc.report());
    run.pooled = poolCalibration(run.perTarget);
    if (options.maxSpins >= 0) run.confusion = confusionOnSpins(root, encoder, scans, run, options);
    return run;
}

}  // namespace proreff
