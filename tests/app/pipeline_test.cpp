// End to end on the tiny preset: generate -> the real loaders read it back -> extract -> the
// stored feature clouds answer a text query where the objects are.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <random>
#include <set>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/features/feature_store.h"
#include "core/geometry/camera.h"
#include "core/matterport/camera_conf.h"
#include "core/matterport/house_file.h"
#include "core/matterport/images.h"
#include "core/search/challenge_io.h"
#include "core/synthhouse/generate_building.h"
#include "core/synthhouse/presets.h"
#include "core/synthhouse/synth_encoders.h"
#include "core/synthhouse/visibility.h"
#include "core/world/connectivity.h"
#include "core/world/data_folder.h"
#include "core/world/goal_viewpoints.h"

#include "run_cli.h"

using namespace proreff;
using namespace proreff::test;
namespace fs = std::filesystem;

namespace {

/// One generated + extracted tiny world shared by the tests of this file (it takes seconds).
class TinyWorld : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        dir_ = new TempDir("pipeline");
        data_ = dir_->path / "data";
        const CliResult g = runCli(
            "generate --preset tiny --seed 5 --width 160 --height 128 --out " + quoted(data_),
            dir_->path);
        ASSERT_EQ(g.exitCode, 0) << g.err;
        const CliResult e = runCli("extract --data " + quoted(data_) + " --grid 8", dir_->path);
        ASSERT_EQ(e.exitCode, 0) << e.err;
    }
    static void TearDownTestSuite() { delete dir_; }

    /// A copy of the shared world in `dir` (for tests that damage it).
    static fs::path copyOfData(const TempDir& dir) {
        fs::copy(data_, dir.path / "data", fs::copy_options::recursive);
        return dir.path / "data";
    }
    /// The depth image of rig image `k` of `scan`'s .conf.
    static fs::path depthImageOf(const fs::path& root, const std::string& scan, size_t k) {
        const ConfImage im = readCameraConf(cameraConfPath(root, scan)).images[k];
        return depthImagePath(root, scan, im.pano, im.camera, im.yaw);
    }

    static TempDir* dir_;
    static fs::path data_;
};

TempDir* TinyWorld::dir_ = nullptr;
fs::path TinyWorld::data_;

bool insideBox(const HouseObject& o, const Eigen::Vector3d& p, double margin) {
    const Eigen::Vector3d axis2 = o.axis0.cross(o.axis1);
    const Eigen::Vector3d d = p - o.center;
    return std::abs(d.dot(o.axis0)) <= o.radii.x() + margin &&
           std::abs(d.dot(o.axis1)) <= o.radii.y() + margin &&
           std::abs(d.dot(axis2)) <= o.radii.z() + margin;
}

}  // namespace

TEST_F(TinyWorld, LoadersReadBackWhatTheGeneratorMade) {
    const DataFolder folder = openDataFolder(data_);
    const auto plans = presetPlan("tiny", 5);
    ASSERT_EQ(folder.scans.size(), plans.size());
    for (const char* split : {"train", "val", "test"})
        EXPECT_FALSE(folder.splits.at(split).empty()) << split;
    for (size_t i = 0; i < plans.size(); ++i) {
        const SynthBuilding b = generateBuilding(plans[i].spec, plans[i].seed);
        ASSERT_EQ(folder.scans[i], b.scan);
        const auto viewpoints = readConnectivity(connectivityPath(data_, b.scan));
        ASSERT_EQ(viewpoints.size(), b.viewpoints.size());
        for (size_t v = 0; v < viewpoints.size(); ++v) {
            EXPECT_EQ(viewpoints[v].id, b.viewpoints[v].id);
            EXPECT_LT((viewpoints[v].pose - b.viewpoints[v].pose).norm(), 1e-9);
            EXPECT_EQ(viewpoints[v].unobstructed, b.viewpoints[v].unobstructed);
        }
        const House house = readHouseFile(houseFilePath(data_, b.scan));
        ASSERT_EQ(house.objects.size(), b.house.objects.size());
        ASSERT_EQ(house.categories.size(), b.house.categories.size());
        EXPECT_EQ(house.levels.size(), b.house.levels.size());
        const CameraConf conf = readCameraConf(cameraConfPath(data_, b.scan));
        ASSERT_EQ(conf.images.size(), 18 * b.viewpoints.size());
        const auto rig = b.rig(0, synthIntrinsics(160, 128));
        const auto images = conf.imagesOf(b.viewpoints[0].id);
        ASSERT_EQ(images.size(), 18u);
        for (size_t r = 0; r < 18; ++r)
            EXPECT_LT((images[r]->camToWorld - rig[r].camToWorld).norm(), 1e-6) << r;
    }
}

TEST_F(TinyWorld, DepthAndInstanceImagesAgreeWithTheAnnotations) {
    // Every pixel's depth, unprojected through the .conf camera, lands in the box of the object
    // its instance id names: images, poses, intrinsics and .house agree end to end.
    const DataFolder folder = openDataFolder(data_);
    const std::string scan = folder.scans[0];
    const House house = readHouseFile(houseFilePath(data_, scan));
    const CameraConf conf = readCameraConf(cameraConfPath(data_, scan));
    size_t checked = 0, inside = 0;
    for (size_t i = 0; i < conf.images.size(); i += 7) {
        const ConfImage& im = conf.images[i];
        const cv::Mat depth =
            readDepthImage(depthImagePath(data_, scan, im.pano, im.camera, im.yaw));
        const cv::Mat ids = readInstanceImage(
            instanceImagePath(data_, scan, im.pano, im.camera, im.yaw), depth.size());
        CameraView cam{im.intrinsics, im.camToWorld};
        cam.intrinsics.width = depth.cols;
        cam.intrinsics.height = depth.rows;
        for (int v = 3; v < depth.rows; v += 17)
            for (int u = 5; u < depth.cols; u += 19) {
                const float d = depth.at<float>(v, u);
                const uint16_t id = ids.at<uint16_t>(v, u);
                if (d <= 0 || id == 0) continue;
                ASSERT_LE(id, house.objects.size());
                const Eigen::Vector3d p = unproject(cam, u + 0.5, v + 0.5, d);
                ++checked;
                inside += insideBox(house.objects[id - 1], p, 0.02);
            }
    }
    ASSERT_GT(checked, 500u);
    EXPECT_GT(double(inside) / double(checked), 0.98) << inside << " of " << checked;
}

TEST_F(TinyWorld, FeatureCloudsAreCompleteAndAnswerTextQueries) {
    const DataFolder folder = openDataFolder(data_);
    for (const std::string& scan : folder.scans) {
        const StoredFeatureCloud dino(featureDir(data_, scan, "synth-dino"));
        const StoredFeatureCloud clip(featureDir(data_, scan, "synth-clip"));
        EXPECT_EQ(dino.dim(), 768);
        EXPECT_EQ(clip.dim(), 512);
        EXPECT_EQ(dino.meta().gridRows, 8);
        const size_t vps = readConnectivity(connectivityPath(data_, scan)).size();
        EXPECT_EQ(dino.meta().viewpoints.size(), vps);
        EXPECT_GT(dino.size(), vps * 18 * 64 * 9 / 10);  // few cells lack depth indoors
        EXPECT_LE(dino.size(), vps * 18 * 64);
    }
    // The best match for a bed's text embedding is on a bed.
    const std::string scan = folder.scans[0];
    const House house = readHouseFile(houseFilePath(data_, scan));
    const StoredFeatureCloud dino(featureDir(data_, scan, "synth-dino"));
    const auto encoder = createWorldEncoder("synth-dino", 8);
    int bestTarget = -1;
    for (size_t c = 0; c < house.categories.size(); ++c)
        if (house.categories[c].name == "bed") bestTarget = int(c);
    ASSERT_GE(bestTarget, 0) << "tiny building 0 has no bed";
    const Eigen::VectorXf text = encoder->encodeText("bed");
    std::vector<float> e(768);
    float best = -2;
    size_t bestPoint = 0;
    for (size_t i = 0; i < dino.size(); ++i) {
        dino.embedding(i, e.data());
        const float s = Eigen::Map<const Eigen::VectorXf>(e.data(), 768).dot(text);
        if (s > best) best = s, bestPoint = i;
    }
    const auto pos = dino.positions();
    const Eigen::Vector3d p(pos[3 * bestPoint], pos[3 * bestPoint + 1], pos[3 * bestPoint + 2]);
    bool onBed = false;
    for (const HouseObject& o : house.objects)
        if (o.category == bestTarget) onBed |= insideBox(o, p, 0.3);
    EXPECT_TRUE(onBed) << "best similarity " << best << " at " << p.transpose();
    EXPECT_GT(best, 0.5f);
}

TEST_F(TinyWorld, ExtractReportsABrokenDepthImageByName) {
    TempDir copy("pipeline_broken");
    const fs::path root = copyOfData(copy);
    const DataFolder folder = openDataFolder(root);
    const fs::path depth = depthImageOf(root, folder.scans[0], 3);
    fs::resize_file(depth, fs::file_size(depth) / 2);
    const CliResult r = runCli("extract --force --data " + quoted(root), copy.path);
    EXPECT_NE(r.exitCode, 0);
    EXPECT_NE(r.err.find(depth.filename().string()), std::string::npos) << r.err;
    // The previous, complete clouds were not replaced by a partial one.
    EXPECT_NO_THROW(StoredFeatureCloud(featureDir(root, folder.scans[0], "synth-dino")));
}

TEST_F(TinyWorld, ExtractBlamesASmallDepthImageNotTheInstanceImageBesideIt) {
    TempDir copy("pipeline_small_depth");
    const fs::path root = copyOfData(copy);
    const DataFolder folder = openDataFolder(root);
    const ConfImage im = readCameraConf(cameraConfPath(root, folder.scans[0])).images[2];
    const fs::path depth = depthImageOf(root, folder.scans[0], 2);
    writeDepthImage(depth, cv::Mat(16, 16, CV_32FC1, cv::Scalar(1.5)));
    const CliResult r =
        runCli("extract --force --encoder synth-dino --data " + quoted(root), copy.path);
    EXPECT_EQ(r.exitCode, 1);
    const std::string instance =
        instanceImagePath(root, folder.scans[0], im.pano, im.camera, im.yaw).filename().string();
    // The error's file is the depth image; the instance image is only named as the intact one.
    EXPECT_NE(r.err.find(depth.string() + ": image is 16x16"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("but " + instance + " beside it"), std::string::npos) << r.err;
}

TEST_F(TinyWorld, ExtractKilledAtRandomMomentsAlwaysLeavesACompleteCloud) {
    TempDir copy("pipeline_kill");
    const fs::path root = copy.path / "data";
    fs::copy(data_, root, fs::copy_options::recursive);
    const DataFolder folder = openDataFolder(root);
    // What every cloud holds before the kills (a re-extraction writes the same values).
    std::vector<fs::path> dirs;
    std::vector<std::vector<uint16_t>> before;
    for (const std::string& scan : folder.scans)
        for (const char* encoder : {"synth-dino", "synth-clip"}) {
            dirs.push_back(featureDir(root, scan, encoder));
            const StoredFeatureCloud cloud(dirs.back());
            before.emplace_back(cloud.embeddings().begin(), cloud.embeddings().end());
        }
    const std::string args = "extract --force --data " + quoted(root) + " --grid 8";
    const auto t0 = std::chrono::steady_clock::now();
    ASSERT_EQ(runCli(args, copy.path).exitCode, 0);
    const int ms = int(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    std::mt19937 rng(5);
    std::uniform_int_distribution<int> delay(5, std::max(10, ms));
    const int wanted = killSweepCount(10);
    int kills = 0, code = -1;
    for (int attempt = 0; attempt < 4 * wanted && kills < wanted; ++attempt) {
        if (!killAfter(spawnCli(args, copy.path), delay(rng), &code)) {
            ASSERT_EQ(code, 0) << slurpFile(copy.path / "spawn_stderr.txt");
            continue;
        }
        ++kills;
        // Whatever the moment, every scan has its complete previous (or new) cloud.
        for (size_t k = 0; k < dirs.size(); ++k) {
            std::vector<uint16_t> now;
            ASSERT_NO_THROW({
                const StoredFeatureCloud cloud(dirs[k]);
                now.assign(cloud.embeddings().begin(), cloud.embeddings().end());
            }) << dirs[k]
               << " after kill " << kills;
            EXPECT_EQ(now, before[k]) << dirs[k] << " after kill " << kills;
        }
    }
    EXPECT_EQ(kills, wanted);
    // The next run finishes and leaves no staging or .old folder behind.
    ASSERT_EQ(runCli(args, copy.path).exitCode, 0);
    for (const fs::path& dir : dirs) {
        EXPECT_TRUE(fs::exists(dir / "meta.json")) << dir;
        EXPECT_FALSE(fs::exists(dir.string() + ".partial")) << dir;
        EXPECT_FALSE(fs::exists(dir.string() + ".old")) << dir;
    }
}

TEST(Generate, SameSeedSameWorldOtherSeedOther) {
    TempDir dir("generate_seed");
    for (const char* name : {"a", "b", "c"}) {
        const std::string seed = std::string(name) == "c" ? "8" : "7";
        const CliResult r = runCli("generate --preset tiny --no-images --seed " + seed + " --out " +
                                       quoted(dir.path / name),
                                   dir.path);
        ASSERT_EQ(r.exitCode, 0) << r.err;
    }
    const auto scansA = readScanList(dir.path / "a" / "scans.txt");
    EXPECT_EQ(scansA, readScanList(dir.path / "b" / "scans.txt"));
    EXPECT_NE(scansA, readScanList(dir.path / "c" / "scans.txt"));
    for (const std::string& scan : scansA) {
        EXPECT_EQ(slurpFile(connectivityPath(dir.path / "a", scan)),
                  slurpFile(connectivityPath(dir.path / "b", scan)));
        EXPECT_EQ(slurpFile(houseFilePath(dir.path / "a", scan)),
                  slurpFile(houseFilePath(dir.path / "b", scan)));
    }
}

TEST(Generate, UnknownPresetListsTheKnownOnes) {
    TempDir dir("generate_bad");
    const CliResult r = runCli("generate --preset huge --out " + quoted(dir.path / "x"), dir.path);
    EXPECT_NE(r.exitCode, 0);
    EXPECT_NE(r.err.find("tiny"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("paper"), std::string::npos) << r.err;
}

TEST_F(TinyWorld, FiguresRenderHeadlesslyAndAreNotBlank) {
    const fs::path out = dir_->path / "figures";
    const CliResult r =
        runCli("figures --data " + quoted(data_) + " --width 320 --height 200 --out " + quoted(out),
               dir_->path);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    for (const char* name : {"building_overview.png", "feature_pca.png", "similarity_kettle.png"}) {
        const cv::Mat image = cv::imread((out / name).string(), cv::IMREAD_COLOR);
        ASSERT_FALSE(image.empty()) << name;
        cv::Scalar mean, stddev;
        cv::meanStdDev(image, mean, stddev);
        EXPECT_GT(stddev[0] + stddev[1] + stddev[2], 20.0) << name << " looks blank";
        EXPECT_NE(r.out.find(name), std::string::npos) << "the verb says where " << name << " is";
    }
    // The overview's legend and scale bar: ink in the white strip under each floor plan.
    const cv::Mat overview = cv::imread((out / "building_overview.png").string());
    ASSERT_GT(overview.rows, 40);
    const cv::Mat strip = overview(cv::Rect(0, overview.rows - 30, overview.cols, 30));
    cv::Mat grey, ink;
    cv::cvtColor(strip, grey, cv::COLOR_BGR2GRAY);
    cv::threshold(grey, ink, 100, 255, cv::THRESH_BINARY_INV);
    EXPECT_GT(cv::countNonZero(ink), 150) << "no legend or scale under the plan";
}

TEST_F(TinyWorld, GoalViewpointsFromImagesAgreeWithTheGeneratorsLineOfSight) {
    const auto plans = presetPlan("tiny", 5);
    size_t agree = 0, generatorGoals = 0, imageGoals = 0, targets = 0;
    for (const BuildingPlan& plan : plans) {
        const SynthBuilding b = generateBuilding(plan.spec, plan.seed);
        const auto goals =
            goalViewpoints(data_, b.scan, readConnectivity(connectivityPath(data_, b.scan)),
                           readHouseFile(houseFilePath(data_, b.scan)));
        ASSERT_EQ(goals.size(), b.house.objects.size());
        for (size_t o = 0; o < goals.size(); ++o) {
            if (!b.objectInfo[o].target) continue;
            ++targets;
            const auto truth = visibleFromViewpoints(b, int(o), 2.5);
            generatorGoals += truth.size();
            imageGoals += goals[o].size();
            for (int v : truth) agree += std::binary_search(goals[o].begin(), goals[o].end(), v);
        }
    }
    ASSERT_GT(targets, 20u);
    // The images see what the generator's centre ray sees (and more: a part of an object can be
    // visible when its centre is hidden).
    EXPECT_GT(double(agree) / double(generatorGoals), 0.8) << agree << " of " << generatorGoals;
    EXPECT_GE(imageGoals, agree);
    EXPECT_LT(double(imageGoals), 3.0 * double(generatorGoals));
}

TEST(GoalViewpoints, WithoutRigImagesTheDistanceRuleOnTheObjectsFloorApplies) {
    House house;
    house.levels = {{0, "", {}, {-10, -10, 0}, {10, 10, 2.5}},
                    {1, "", {}, {-10, -10, 3}, {10, 10, 5.5}}};
    house.regions = {{0, 0, "k", {}, {}, {}, 2.5}, {1, 1, "b", {}, {}, {}, 2.5}};
    HouseObject kettle;
    kettle.index = 0;
    kettle.region = 0;
    kettle.center = {1, 0, 0.9};
    house.objects = {kettle};
    auto vp = [](double x, double z) {
        Viewpoint v;
        v.pose.block<3, 1>(0, 3) = Eigen::Vector3d(x, 0, z + 1.5);
        v.height = 1.5;
        return v;
    };
    const std::vector<Viewpoint> viewpoints = {vp(0, 0), vp(4, 0), vp(1, 3), vp(1.5, 0), vp(7, 0)};
    TempDir dir("goals_real");
    GoalOptions options;
    options.maxDistance = 5.0;  // the one upstairs is 3.6 m away, but on another floor
    EXPECT_EQ(resolvedGoalSource(dir.path, "scan", GoalSource::Auto), GoalSource::Distance);
    const auto goals = goalViewpoints(dir.path, "scan", viewpoints, house, options);
    ASSERT_EQ(goals.size(), 1u);
    EXPECT_EQ(goals[0], (std::vector<int>{0, 1, 3}));
}

namespace {

/// Agreement of the box rule with the instance rule over the target objects of the tiny world.
struct GoalAgreement {
    size_t objects = 0, identical = 0, both = 0, either = 0, onlyBoxes = 0;
    double jaccardSum = 0;
};

}  // namespace

TEST_F(TinyWorld, GoalsFromBoxesAgreeWithGoalsFromInstanceImages) {
    GoalAgreement a;
    for (const BuildingPlan& plan : presetPlan("tiny", 5)) {
        const SynthBuilding b = generateBuilding(plan.spec, plan.seed);
        const auto viewpoints = readConnectivity(connectivityPath(data_, b.scan));
        const House house = readHouseFile(houseFilePath(data_, b.scan));
        GoalOptions options;
        options.source = GoalSource::Instances;
        const auto instances = goalViewpoints(data_, b.scan, viewpoints, house, options);
        options.source = GoalSource::Boxes;
        const auto boxes = goalViewpoints(data_, b.scan, viewpoints, house, options);
        ASSERT_EQ(boxes.size(), house.objects.size());
        for (size_t o = 0; o < house.objects.size(); ++o) {
            if (!b.objectInfo[o].target) continue;
            std::vector<int> both;
            std::set_intersection(instances[o].begin(), instances[o].end(), boxes[o].begin(),
                                  boxes[o].end(), std::back_inserter(both));
            const size_t either = instances[o].size() + boxes[o].size() - both.size();
            ++a.objects;
            a.identical += instances[o] == boxes[o];
            a.both += both.size();
            a.either += either;
            a.onlyBoxes += boxes[o].size() - both.size();
            a.jaccardSum += either == 0 ? 1.0 : double(both.size()) / double(either);
        }
    }
    ASSERT_GT(a.objects, 20u);
    ASSERT_GT(a.either, 50u);
    const double pairs = double(a.both) / double(a.either);
    const double jaccard = a.jaccardSum / double(a.objects);
    const double identical = double(a.identical) / double(a.objects);
    std::printf(
        "box vs instance goals over %zu target objects: mean Jaccard %.3f, goal pairs in "
        "both / in either %zu / %zu = %.3f (%zu of the others from boxes only), "
        "identical sets %.3f\n",
        a.objects, jaccard, a.both, a.either, pairs, a.onlyBoxes, identical);
    // Measured (seed 5, 160 x 128): Jaccard 0.981, pairs 450 / 461 = 0.976, identical 0.950, every
    // other pair from boxes only (README "Challenges"). The thresholds leave a margin of about 0.08
    // to 0.1 below them (some 13 more objects with differing sets fail the last).
    EXPECT_GT(pairs, 0.9) << a.both << " of " << a.either;
    EXPECT_GT(jaccard, 0.9);
    EXPECT_GT(identical, 0.85);
}

TEST_F(TinyWorld, ChallengesWithGoalsFromBoxesHaveTheBoxRulesGoals) {
    TempDir scratch("pipeline_box_challenges");
    const fs::path file = scratch.path / "challenges.json";
    const CliResult r = runCli("challenges --data " + quoted(data_) +
                                   " --split test --seed 2 --goals boxes --out " + quoted(file),
                               scratch.path);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.err.find("derived (boxes)"), std::string::npos) << r.err;
    const ChallengeSet set = readChallenges(file);
    ASSERT_FALSE(set.challenges.empty());
    // Per challenge, the goals the rule gives its target: every included viewpoint that is a goal
    // of an object of the target's category.
    auto goalsOf = [&](const Challenge& c, GoalSource source) {
        const auto viewpoints = readConnectivity(connectivityPath(data_, c.scan));
        const House house = readHouseFile(houseFilePath(data_, c.scan));
        GoalOptions options;
        options.source = source;
        const auto goals = goalViewpoints(data_, c.scan, viewpoints, house, options);
        std::set<std::string> ids;
        for (size_t o = 0; o < house.objects.size(); ++o) {
            const int k = house.objects[o].category;
            if (k >= 0 && house.categories[size_t(k)].name == c.target)
                for (int v : goals[o]) ids.insert(viewpoints[size_t(v)].id);
        }
        return ids;
    };
    for (const Challenge& c : set.challenges) {
        const std::set<std::string> goals(c.goals.begin(), c.goals.end());
        EXPECT_EQ(goals, goalsOf(c, GoalSource::Boxes)) << c.id;
    }
    // The rules agree on most goals, so the option's arrival is shown where they cannot both
    // run: without instance images, auto is the box rule and `--goals instances` fails.
    const fs::path root = copyOfData(scratch);
    for (const std::string& scan : openDataFolder(root).scans)
        fs::remove_all(root / scan / "synth_instance_images");
    const fs::path autoFile = scratch.path / "auto.json";
    const CliResult automatic = runCli(
        "challenges --data " + quoted(root) + " --split test --seed 2 --out " + quoted(autoFile),
        scratch.path);
    ASSERT_EQ(automatic.exitCode, 0) << automatic.err;
    EXPECT_NE(automatic.err.find("derived (boxes)"), std::string::npos) << automatic.err;
    const ChallengeSet same = readChallenges(autoFile);
    ASSERT_EQ(same.challenges.size(), set.challenges.size());
    for (size_t i = 0; i < set.challenges.size(); ++i) {
        EXPECT_EQ(same.challenges[i].target, set.challenges[i].target) << i;
        EXPECT_EQ(same.challenges[i].start, set.challenges[i].start) << i;
        EXPECT_EQ(same.challenges[i].goals, set.challenges[i].goals) << i;
    }
    const CliResult instances = runCli("challenges --data " + quoted(root) +
                                           " --split test --seed 2 --goals instances --out " +
                                           quoted(scratch.path / "instances.json"),
                                       scratch.path);
    EXPECT_NE(instances.exitCode, 0);
    EXPECT_NE(instances.err.find("synth_instance_images"), std::string::npos) << instances.err;
    const CliResult bad = runCli("challenges --data " + quoted(data_) + " --goals distance --out " +
                                     quoted(scratch.path / "x.json"),
                                 scratch.path);
    EXPECT_EQ(bad.exitCode, 1);
    EXPECT_NE(bad.err.find("--goals"), std::string::npos) << bad.err;
}
