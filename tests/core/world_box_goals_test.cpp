// The box rule for goal viewpoints (core/world/box_goals.h) on hand-made depth images: a box seen
// in the open is a goal, one behind a closer wall, beyond the depth limit or under the pixel
// threshold is not; goalViewpoints() dispatches on GoalOptions::source.
#include <gtest/gtest.h>

#include <optional>

#include "core/errors.h"
#include "core/geometry/camera.h"
#include "core/matterport/camera_conf.h"
#include "core/matterport/images.h"
#include "core/world/box_goals.h"
#include "core/world/goal_viewpoints.h"
#include "world_test_util.h"

using namespace proreff;
using namespace proreff::test;
namespace fs = std::filesystem;

namespace {

constexpr int kWidth = 320, kHeight = 256;  // 16 px = the default minPixelShare

Intrinsics intrinsics() {
    Intrinsics k;
    k.width = kWidth;
    k.height = kHeight;
    k.fx = k.fy = 200;
    k.cx = kWidth / 2.0;
    k.cy = kHeight / 2.0;
    return k;
}

/// A camera at `position` looking along +x (horizontal).
CameraView cameraAt(const Eigen::Vector3d& position) {
    return {intrinsics(), lookPose(position, 0, 0)};
}

HouseObject box(const Eigen::Vector3d& center, const Eigen::Vector3d& radii) {
    HouseObject o;
    o.center = center;
    o.radii = radii;
    return o;
}

/// The depth image of axis-aligned boxes in front of a camera looking along +x: each pixel sees
/// the nearest box front face (x = center.x - radii.x) its ray meets, else `wall` (when set and
/// nearer), else a far wall at 6 m. `hits` (optional) counts the pixels that see a box.
cv::Mat renderDepth(const CameraView& cam, const std::vector<HouseObject>& boxes,
                    std::optional<double> wall, int* hits = nullptr) {
    cv::Mat depth(kHeight, kWidth, CV_32FC1);
    const Eigen::Vector3d origin = cam.camToWorld.topRightCorner<3, 1>();
    if (hits) *hits = 0;
    for (int r = 0; r < kHeight; ++r)
        for (int c = 0; c < kWidth; ++c) {
            double best = wall.value_or(6.0);
            bool onBox = false;
            for (const HouseObject& b : boxes) {
                const double t = b.center.x() - b.radii.x() - origin.x();
                const Eigen::Vector3d p = unproject(cam, c + 0.5, r + 0.5, t);
                if (t > 0 && t < best && std::abs(p.y() - b.center.y()) <= b.radii.y() &&
                    std::abs(p.z() - b.center.z()) <= b.radii.z())
                    best = t, onBox = true;
            }
            depth.at<float>(r, c) = float(best);
            if (hits) *hits += onBox;
        }
    return depth;
}

int countOne(const cv::Mat& depth, const CameraView& cam, const HouseObject& o,
             double maxDistance = 2.5) {
    return boxPixelCounts(depth, cam, {o}, maxDistance).at(0);
}

}  // namespace

TEST(BoxGoals, ABoxInTheOpenCountsTheDepthPixelsOnItsFace) {
    const CameraView cam = cameraAt({0, 0, 1.5});
    const HouseObject o = box({2, 0, 1.5}, {0.1, 0.15, 0.05});
    int hits = 0;
    const cv::Mat depth = renderDepth(cam, {o}, std::nullopt, &hits);
    ASSERT_GT(hits, 300);  // ~ (0.3 m / 1.9 m x 200 px) x (0.1 m / 1.9 m x 200 px)
    EXPECT_NEAR(countOne(depth, cam, o), hits, 0.02 * hits + 2);
    // The same box described with other axes (swapped, flipped, not unit length) is the same box.
    HouseObject turned = o;
    turned.axis0 = {0, 3, 0};
    turned.axis1 = {-1, 0, 0};  // axis0 x axis1 = +z
    turned.radii = {0.15, 0.1, 0.05};
    EXPECT_EQ(countOne(depth, cam, turned), countOne(depth, cam, o));
    turned.radii = {0.1, 0.15, 0.05};  // the extents must follow their axes
    EXPECT_NE(countOne(depth, cam, turned), countOne(depth, cam, o));
}

TEST(BoxGoals, ACloserWallOccludesTheBox) {
    const CameraView cam = cameraAt({0, 0, 1.5});
    const HouseObject o = box({2, 0, 1.5}, {0.1, 0.1, 0.1});
    EXPECT_EQ(countOne(renderDepth(cam, {o}, 1.0), cam, o), 0);
    // The same wall behind the box hides nothing.
    EXPECT_GT(countOne(renderDepth(cam, {o}, 3.0), cam, o), 300);
}

TEST(BoxGoals, TheSlackIsMeasuredAlongTheRay) {
    // A surface 7.3 cm (axial) in front of a box's front face (x = 1.45): within the slack at the
    // image centre (5 cm + 2% of 1.38 m = 7.8 cm), but at the rim (u ~ 15, 1.23 m of ray per
    // axial metre) it is 9 cm in front along the ray, more than the slack there (8.4 cm).
    const CameraView cam = cameraAt({0, 0, 1.5});
    const cv::Mat depth(kHeight, kWidth, CV_32FC1, cv::Scalar(1.45 - 0.073));
    EXPECT_GT(countOne(depth, cam, box({1.5, 0, 1.5}, {0.05, 0.05, 0.05})), 150);
    const HouseObject rim = box({1.5, 1.09, 1.5}, {0.05, 0.05, 0.05});
    ASSERT_GT(countOne(cv::Mat(kHeight, kWidth, CV_32FC1, cv::Scalar(1.45)), cam, rim), 150);
    EXPECT_EQ(countOne(depth, cam, rim), 0);
}

TEST(BoxGoals, AnEmptyBoxOutlineShowingTheWallBehindIsNotTheBox) {
    const CameraView cam = cameraAt({0, 0, 1.5});
    const HouseObject o = box({2, 0, 1.5}, {0.1, 0.1, 0.1});
    // The depth image sees a wall 1 m behind the box: the box is not there.
    EXPECT_EQ(countOne(renderDepth(cam, {}, 3.1), cam, o), 0);
    // A wall on the box's back face (a picture on a wall) is within the box.
    EXPECT_GT(countOne(renderDepth(cam, {}, 2.1), cam, o), 300);
}

TEST(BoxGoals, DepthBeyondTheLimitOrMissingNeverCounts) {
    const CameraView cam = cameraAt({0, 0, 1.5});
    const HouseObject far = box({3, 0, 1.5}, {0.1, 0.1, 0.1});  // face at 2.9 m
    const cv::Mat depth = renderDepth(cam, {far}, std::nullopt);
    EXPECT_EQ(countOne(depth, cam, far, 2.5), 0);
    EXPECT_GT(countOne(depth, cam, far, 4.0), 150);  // ~ (0.2 m / 2.9 m x 200 px)^2
    const cv::Mat missing = cv::Mat::zeros(kHeight, kWidth, CV_32FC1);
    EXPECT_EQ(countOne(missing, cam, far, 4.0), 0);
}

TEST(BoxGoals, BoxesBehindOutsideOrDegenerateCountNothing) {
    const CameraView cam = cameraAt({0, 0, 1.5});
    const cv::Mat depth(kHeight, kWidth, CV_32FC1, cv::Scalar(1.0));
    EXPECT_EQ(countOne(depth, cam, box({-1, 0, 1.5}, {0.2, 0.2, 0.2})), 0);  // behind
    EXPECT_EQ(countOne(depth, cam, box({1, 3, 1.5}, {0.2, 0.2, 0.2})), 0);   // off to the side
    EXPECT_GT(countOne(depth, cam, box({1, 0, 1.5}, {0.2, 0.2, 0.2})), 1000);
    HouseObject bad = box({1, 0, 1.5}, {0.2, -0.2, 0.2});
    EXPECT_EQ(countOne(depth, cam, bad), 0);
    bad = box({1, 0, 1.5}, {0.2, 0.2, 0.2});
    bad.axis1 = bad.axis0;
    EXPECT_EQ(countOne(depth, cam, bad), 0);
    bad.axis1 = {0, 0, 0};
    EXPECT_EQ(countOne(depth, cam, bad), 0);
    // A box around the camera (a room) counts every pixel whose depth lies inside it.
    EXPECT_EQ(countOne(depth, cam, box({0, 0, 1.5}, {2, 2, 2})), kWidth * kHeight);
}

TEST(BoxGoals, AFloorReachingBehindTheCameraCountsItsNearRowsOnly) {
    // A floor slab (top at z = 0) around and behind a camera 1.5 m up: pixel row r sees it at
    // axial depth 1.5 fy / (r + 0.5 - cy); within 2.5 m from row 248 on (8 rows).
    const CameraView cam = cameraAt({0, 0, 1.5});
    const HouseObject floor = box({0, 0, -0.05}, {3, 3, 0.05});
    cv::Mat depth(kHeight, kWidth, CV_32FC1, cv::Scalar(6.0));
    for (int r = kHeight / 2; r < kHeight; ++r)
        depth.row(r).setTo(1.5 * cam.intrinsics.fy / (r + 0.5 - cam.intrinsics.cy));
    EXPECT_EQ(countOne(depth, cam, floor), 8 * kWidth);
    // Behind a wall 1 m away, none of it.
    EXPECT_EQ(countOne(cv::Mat(kHeight, kWidth, CV_32FC1, cv::Scalar(1.0)), cam, floor), 0);
}

TEST(BoxGoals, AWrongImageIsADataError) {
    const CameraView cam = cameraAt({0, 0, 1.5});
    const HouseObject o = box({2, 0, 1.5}, {0.1, 0.1, 0.1});
    EXPECT_THROW(boxPixelCounts(cv::Mat::zeros(kHeight, kWidth, CV_16UC1), cam, {o}, 2.5),
                 DataError);
    EXPECT_THROW(boxPixelCounts(cv::Mat::zeros(kHeight / 2, kWidth, CV_32FC1), cam, {o}, 2.5),
                 DataError);
}

// With a .conf, Auto is the box rule (without one, the distance rule: tests/app/pipeline_test.cpp).
// Four viewpoints 20 m apart, one image each, each with its own object: seen (0), behind a wall
// (1), beyond 2.5 m (2), too small (3); a fifth viewpoint, not included, sees a copy of case 0.
class BoxGoalsOnFiles : public ::testing::Test {
  protected:
    void SetUp() override {
        const std::vector<HouseObject> objects = {
            box({2, 0, 1.5}, {0.1, 0.1, 0.1}), box({2, 20, 1.5}, {0.1, 0.1, 0.1}),
            box({3, 40, 1.5}, {0.1, 0.1, 0.1}), box({2, 60, 1.5}, {0.01, 0.01, 0.01})};
        const std::vector<std::optional<double>> walls = {std::nullopt, 1.0, std::nullopt,
                                                          std::nullopt, std::nullopt};
        std::vector<Eigen::Vector3d> positions;
        for (int v = 0; v < 5; ++v) positions.push_back({0, 20.0 * (v % 4), 1.5});
        viewpoints_ = makeViewpoints(positions);
        viewpoints_[4].included = false;
        for (size_t i = 0; i < objects.size(); ++i) {
            HouseObject o = objects[i];
            o.index = int(i);
            house_.objects.push_back(o);
        }
        CameraConf conf;
        for (int v = 0; v < 5; ++v) {
            const CameraView cam = cameraAt(positions[size_t(v)]);
            ConfImage im;
            im.pano = viewpoints_[size_t(v)].id;
            im.intrinsics = cam.intrinsics;
            im.intrinsics.width = im.intrinsics.height = 0;  // as the .conf reader gives them
            im.camToWorld = cam.camToWorld;
            conf.images.push_back(im);
            writeDepthImage(depthImagePath(dir_.path(), "scan", im.pano, 0, 0),
                            renderDepth(cam, {objects[size_t(v % 4)]}, walls[size_t(v)]));
        }
        writeCameraConf(cameraConfPath(dir_.path(), "scan"), conf);
    }

    std::vector<std::vector<int>> goals(const GoalOptions& options) const {
        return goalViewpoints(dir_.path(), "scan", viewpoints_, house_, options);
    }

    TempDir dir_;
    std::vector<Viewpoint> viewpoints_;
    House house_;
};

TEST_F(BoxGoalsOnFiles, OnlyTheUnoccludedNearLargeEnoughBoxIsAGoal) {
    GoalOptions options;
    options.threads = 2;
    const auto expected = std::vector<std::vector<int>>{{0}, {}, {}, {}};
    for (GoalSource s : {GoalSource::Auto, GoalSource::Boxes}) {  // no instance images: boxes
        options.source = s;
        EXPECT_EQ(goals(options), expected) << goalSourceName(s);
    }
    EXPECT_EQ(resolvedGoalSource(dir_.path(), "scan", GoalSource::Auto), GoalSource::Boxes);
    EXPECT_EQ(resolvedGoalSource(dir_.path(), "other", GoalSource::Auto), GoalSource::Distance);
    EXPECT_EQ(resolvedGoalSource(dir_.path(), "other", GoalSource::Boxes), GoalSource::Boxes);
    // The far box and the small one fail only their own limit.
    options.maxDistance = 4.0;
    EXPECT_EQ(goals(options)[2], std::vector<int>{2});
    options.maxDistance = 2.5;
    options.minPixelShare = 1.0 / (kWidth * kHeight);  // 1 px
    EXPECT_EQ(goals(options)[3], std::vector<int>{3});
    EXPECT_EQ(goals(options)[1], std::vector<int>{});
}

TEST_F(BoxGoalsOnFiles, InstancesWithoutInstanceImagesAndAMissingDepthImageAreDataErrors) {
    GoalOptions options;
    options.source = GoalSource::Instances;
    try {
        goals(options);
        ADD_FAILURE() << "no DataError";
    } catch (const DataError& e) {
        EXPECT_NE(e.path().find("synth_instance_images"), std::string::npos) << e.what();
    }
    const fs::path depth = depthImagePath(dir_.path(), "scan", viewpoints_[2].id, 0, 0);
    fs::remove(depth);
    try {
        goals({});
        ADD_FAILURE() << "no DataError";
    } catch (const DataError& e) {
        EXPECT_EQ(e.path(), depth.string());
    }
}

TEST(GoalSourceNames, ParseAndNameRoundTrip) {
    EXPECT_EQ(goalSourceNames(), (std::vector<std::string>{"auto", "instances", "boxes"}));
    for (const std::string& name : goalSourceNames())
        EXPECT_EQ(goalSourceName(parseGoalSource(name)), name);
    EXPECT_STREQ(goalSourceName(GoalSource::Distance), "distance");  // resolved, not chosen
    EXPECT_THROW(parseGoalSource("distance"), UsageError);
}
