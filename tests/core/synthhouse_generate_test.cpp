#include <gtest/gtest.h>

#include <algorithm>

#include <chrono>
#include <cmath>
#include <set>

#include "core/errors.h"
#include "core/synthhouse/catalogue.h"
#include "core/synthhouse/visibility.h"
#include "synthhouse_test_util.h"

namespace proreff {
namespace {

using testing::componentCount;
using testing::components;
using testing::floorZ;

BuildingSpec twoFloorSpec() {
    BuildingSpec s;
    s.floors = 2;
    s.minWidth = 9.5;
    s.maxWidth = 10.5;
    return s;
}

TEST(SynthGenerate, SameSeedGivesTheIdenticalBuilding) {
    const SynthBuilding a = generateBuilding(twoFloorSpec(), 42);
    const SynthBuilding b = generateBuilding(twoFloorSpec(), 42);
    EXPECT_EQ(a.scan, b.scan);
    ASSERT_EQ(a.viewpoints.size(), b.viewpoints.size());
    for (size_t i = 0; i < a.viewpoints.size(); ++i) {
        EXPECT_EQ(a.viewpoints[i].id, b.viewpoints[i].id);
        EXPECT_EQ(a.viewpoints[i].pose, b.viewpoints[i].pose);
        EXPECT_EQ(a.viewpoints[i].height, b.viewpoints[i].height);
        EXPECT_EQ(a.viewpoints[i].visible, b.viewpoints[i].visible);
        EXPECT_EQ(a.viewpoints[i].unobstructed, b.viewpoints[i].unobstructed);
    }
    ASSERT_EQ(a.house.objects.size(), b.house.objects.size());
    for (size_t i = 0; i < a.house.objects.size(); ++i) {
        EXPECT_EQ(a.house.objects[i].center, b.house.objects[i].center);
        EXPECT_EQ(a.house.objects[i].radii, b.house.objects[i].radii);
        EXPECT_EQ(a.house.objects[i].category, b.house.objects[i].category);
    }
    ASSERT_EQ(a.house.regions.size(), b.house.regions.size());
    EXPECT_EQ(a.mesh.positions, b.mesh.positions);
    EXPECT_EQ(a.mesh.colors, b.mesh.colors);
    EXPECT_EQ(a.mesh.instances, b.mesh.instances);
    EXPECT_EQ(a.mesh.indices, b.mesh.indices);
}

TEST(SynthGenerate, DifferentSeedsGiveDifferentBuildings) {
    const SynthBuilding a = generateBuilding(twoFloorSpec(), 1);
    const SynthBuilding b = generateBuilding(twoFloorSpec(), 2);
    EXPECT_NE(a.scan, b.scan);
    EXPECT_NE(a.viewpoints.front().id, b.viewpoints.front().id);
    EXPECT_FALSE(a.viewpoints.size() == b.viewpoints.size() &&
                 a.viewpoints[0].position() == b.viewpoints[0].position() &&
                 a.house.objects.size() == b.house.objects.size());
    EXPECT_NE(a.mesh.positions, b.mesh.positions);
}

TEST(SynthGenerate, NamesAndIdsFollowMatterport) {
    const SynthBuilding b = generateBuilding(twoFloorSpec(), 7);
    ASSERT_EQ(b.scan.size(), 11u);
    for (char c : b.scan) EXPECT_TRUE(std::isalnum(static_cast<unsigned char>(c))) << b.scan;
    std::set<std::string> ids;
    for (const auto& v : b.viewpoints) {
        ASSERT_EQ(v.id.size(), 32u);
        for (char c : v.id)
            EXPECT_TRUE(std::isxdigit(static_cast<unsigned char>(c)) && !std::isupper(c));
        ids.insert(v.id);
    }
    EXPECT_EQ(ids.size(), b.viewpoints.size());
    EXPECT_EQ(synthScanName(7), b.scan);
    ASSERT_EQ(b.house.panoramas.size(), b.viewpoints.size());
    for (size_t i = 0; i < b.viewpoints.size(); ++i) {
        EXPECT_EQ(b.house.panoramas[i].name, b.viewpoints[i].id);
        EXPECT_TRUE(b.house.panoramas[i].position.isApprox(b.viewpoints[i].position()));
    }
}

TEST(SynthGenerate, PosesAreOpenCvCamerasAtCameraHeight) {
    const SynthBuilding b = generateBuilding(twoFloorSpec(), 9);
    for (size_t i = 0; i < b.viewpoints.size(); ++i) {
        const Viewpoint& v = b.viewpoints[i];
        const Eigen::Matrix3d r = v.pose.block<3, 3>(0, 0);
        EXPECT_TRUE(r.col(0).isApprox(Eigen::Vector3d(0, -1, 0)));  // x right
        EXPECT_TRUE(r.col(1).isApprox(Eigen::Vector3d(0, 0, -1)));  // y down
        EXPECT_TRUE(r.col(2).isApprox(Eigen::Vector3d(1, 0, 0)));   // z forward, heading 0
        EXPECT_NEAR(r.determinant(), 1.0, 1e-12);
        EXPECT_EQ(v.pose.row(3), Eigen::RowVector4d(0, 0, 0, 1));
        EXPECT_TRUE(v.included);
        EXPECT_GE(v.height, 1.38);
        EXPECT_LE(v.height, 1.62);
        if (!b.viewpointOnStairs[i])
            EXPECT_NEAR(v.position().z() - floorZ(b, b.viewpointLevel[i]), v.height, 1e-9);
        else
            EXPECT_GT(v.position().z() - floorZ(b, b.viewpointLevel[i]), v.height + 0.1);
    }
}

TEST(SynthGenerate, LinkFlagsAreSymmetricAndVisibleCoversUnobstructed) {
    const SynthBuilding b = generateBuilding(twoFloorSpec(), 11);
    const size_t n = b.viewpoints.size();
    for (size_t i = 0; i < n; ++i) {
        ASSERT_EQ(b.viewpoints[i].visible.size(), n);
        ASSERT_EQ(b.viewpoints[i].unobstructed.size(), n);
        EXPECT_FALSE(b.viewpoints[i].unobstructed[i]);
        for (size_t j = 0; j < n; ++j) {
            EXPECT_EQ(b.viewpoints[i].unobstructed[j], b.viewpoints[j].unobstructed[i]);
            EXPECT_EQ(b.viewpoints[i].visible[j], b.viewpoints[j].visible[i]);
            if (b.viewpoints[i].unobstructed[j]) {
                EXPECT_TRUE(b.viewpoints[i].visible[j]);
            }
        }
    }
    EXPECT_EQ(componentCount(components(b)), 1);
}

TEST(SynthGenerate, MeshInstancesMapToHouseObjects) {
    const SynthBuilding b = generateBuilding(twoFloorSpec(), 13);
    const size_t objects = b.house.objects.size();
    ASSERT_EQ(b.objectInfo.size(), objects);
    ASSERT_EQ(b.mesh.instances.size(), b.mesh.positions.size());
    ASSERT_EQ(b.mesh.colors.size(), b.mesh.positions.size());
    std::vector<int> seen(objects + 1, 0);
    for (uint32_t id : b.mesh.instances) {
        ASSERT_GE(id, 1u);
        ASSERT_LE(id, objects);
        seen[id] = 1;
    }
    for (size_t i = 0; i < objects; ++i) EXPECT_TRUE(seen[i + 1]) << "object " << i << " drawn";
    // Each object's vertices lie in its box.
    for (size_t v = 0; v < b.mesh.positions.size(); v += 7) {
        const HouseObject& o = b.house.objects[b.mesh.instances[v] - 1];
        const Eigen::Vector3d p = b.mesh.positions[v].cast<double>() - o.center;
        EXPECT_LE(std::abs(p.dot(o.axis0)), o.radii.x() + 1e-4);
        EXPECT_LE(std::abs(p.dot(o.axis1)), o.radii.y() + 1e-4);
        EXPECT_LE(std::abs(p.z()), o.radii.z() + 1e-4);
    }
    for (uint32_t i : b.mesh.indices) ASSERT_LT(i, b.mesh.positions.size());
}

TEST(SynthGenerate, HouseRegionsLevelsAndCategoriesAreConsistent) {
    const SynthBuilding b = generateBuilding(twoFloorSpec(), 15);
    EXPECT_EQ(b.house.levels.size(), 2u);
    const Catalogue& cat = synthCatalogue();
    ASSERT_EQ(b.house.categories.size(), cat.categories.size());
    for (const auto& r : b.house.regions) {
        EXPECT_NO_THROW(cat.room(r.label));
        EXPECT_GE(r.level, 0);
        EXPECT_LT(r.level, 2);
        EXPECT_NEAR(r.height, r.boxMax.z() - r.boxMin.z(), 1e-9);
        EXPECT_GT(r.height, 2.4);
        EXPECT_LT(r.height, 2.9);
    }
    int stairs = 0;
    for (const auto& r : b.house.regions) stairs += r.label == "s";
    EXPECT_EQ(stairs, 2) << "a stairwell on each floor";
    for (const auto& o : b.house.objects) {
        ASSERT_GE(o.region, 0);
        ASSERT_LT(o.region, static_cast<int>(b.house.regions.size()));
        EXPECT_TRUE(o.axis0.cross(o.axis1).isApprox(Eigen::Vector3d::UnitZ()));
        EXPECT_GE(o.radii.minCoeff(), 0.0);
    }
    // Every room has a viewpoint.
    std::vector<int> perRegion(b.house.regions.size(), 0);
    for (const auto& p : b.house.panoramas)
        if (p.region >= 0) ++perRegion[static_cast<size_t>(p.region)];
    for (size_t r = 0; r < perRegion.size(); ++r)
        EXPECT_GT(perRegion[r], 0) << "region " << r << " " << b.house.regions[r].label;
}

TEST(SynthGenerate, RigHas18CamerasAtTheViewpoint) {
    const SynthBuilding b = generateBuilding(twoFloorSpec(), 17);
    const Intrinsics k = synthIntrinsics();
    const auto rig = b.rig(0, k);
    ASSERT_EQ(rig.size(), 18u);
    for (size_t i = 0; i < rig.size(); ++i) {
        const Eigen::Vector3d at = rig[i].camToWorld.col(3).head<3>();
        EXPECT_TRUE(at.isApprox(b.viewpoints[0].position()));
        const Eigen::Vector3d forward = -rig[i].camToWorld.col(2).head<3>();
        const double elevation = std::asin(forward.z()) * 180 / M_PI;
        EXPECT_NEAR(elevation, (static_cast<int>(i / 6) - 1) * 30.0, 1e-9);
        const double heading = std::atan2(forward.y(), forward.x()) * 180 / M_PI;
        const double expected = (i % 6) * 60.0;
        EXPECT_NEAR(std::remainder(heading - expected, 360.0), 0.0, 1e-9);
    }
    EXPECT_THROW(b.rig(b.viewpoints.size(), k), std::out_of_range);
}

TEST(SynthGenerate, IntrinsicsMatchMatterportFieldOfView) {
    const Intrinsics k = synthIntrinsics();
    EXPECT_EQ(k.width, 320);
    EXPECT_EQ(k.height, 256);
    EXPECT_NEAR(k.fx, 269, 1);
    EXPECT_EQ(k.fx, k.fy);
    EXPECT_EQ(k.cx, 160);
    EXPECT_EQ(k.cy, 128);
    EXPECT_NEAR(2 * std::atan(k.width / (2 * k.fx)) * 180 / M_PI, 61.5, 0.5);
    const Intrinsics big = synthIntrinsics(640, 512);
    EXPECT_NEAR(big.fx, 2 * k.fx, 1e-9);
}

TEST(SynthGenerate, TinyPresetIsSmallAndFast) {
    const auto t0 = std::chrono::steady_clock::now();
    const auto tiny = testing::generatePreset("tiny", 3);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_LT(s, 2.0);
    ASSERT_EQ(tiny.size(), 3u);
    int twoFloor = 0;
    for (const auto& b : tiny) {
        EXPECT_GE(b.viewpoints.size(), 8u);
        // The two-floor one carries a stairwell (landings, steps) and is larger.
        EXPECT_LE(b.viewpoints.size(), b.house.levels.size() == 2 ? 36u : 22u);
        twoFloor += b.house.levels.size() == 2;
    }
    EXPECT_EQ(twoFloor, 1);
}

TEST(SynthGenerate, DefaultPresetHasSmallTrainHousesAndRealSizeTestHouses) {
    // The main job's world (seed 1): train and val houses stay small (the shipped fields train in
    // minutes); the test houses are of real size, so its benchmark means something.
    const auto plans = presetPlan("default", 1);
    std::vector<size_t> test;
    int multiFloorTest = 0;
    for (const auto& p : plans) {
        const SynthBuilding b = generateBuilding(p.spec, p.seed);
        EXPECT_EQ(componentCount(components(b)), 1) << b.scan;
        if (p.split != "test") {
            EXPECT_GE(b.viewpoints.size(), 12u) << b.scan;
            EXPECT_LE(b.viewpoints.size(), b.house.levels.size() == 2 ? 42u : 30u) << b.scan;
            continue;
        }
        test.push_back(b.viewpoints.size());
        multiFloorTest += b.house.levels.size() >= 2;
    }
    // At least 15 challenges at the paper's 5 per building, a median near Matterport3D's 102.
    ASSERT_GE(test.size(), 3u);
    std::sort(test.begin(), test.end());
    const size_t median = test[test.size() / 2];
    EXPECT_GE(median, 80u);
    EXPECT_LE(median, 130u);
    EXPECT_GE(multiFloorTest, 1);
}

TEST(SynthGenerate, InvalidSpecThrowsUsageError) {
    BuildingSpec s;
    s.floors = 6;
    EXPECT_THROW(generateBuilding(s, 1), UsageError);
}

TEST(SynthVisibility, GoalViewpointsSeeTheObjectFromNearby) {
    const SynthBuilding b = generateBuilding(twoFloorSpec(), 19);
    int targets = 0, withGoal = 0;
    for (size_t o = 0; o < b.house.objects.size(); ++o) {
        if (!b.objectInfo[o].target) continue;
        ++targets;
        const auto goals = visibleFromViewpoints(b, static_cast<int>(o));
        withGoal += !goals.empty();
        for (int v : goals) {
            EXPECT_EQ(b.viewpointLevel[static_cast<size_t>(v)], b.objectInfo[o].level);
            EXPECT_LE((b.viewpoints[static_cast<size_t>(v)].position() - b.house.objects[o].center)
                          .norm(),
                      2.5);
        }
        // A larger radius never sees less.
        EXPECT_GE(visibleFromViewpoints(b, static_cast<int>(o), 5.0).size(), goals.size());
    }
    EXPECT_GT(targets, 10);
    EXPECT_EQ(targets - withGoal, b.stats.targetsWithoutGoal);
    EXPECT_GE(withGoal, 0.9 * targets);
    EXPECT_TRUE(visibleFromViewpoints(b, -1).empty());
    EXPECT_TRUE(visibleFromViewpoints(b, static_cast<int>(b.house.objects.size())).empty());
}

TEST(SynthVisibility, SegmentBoxTest) {
    const Eigen::AlignedBox3d box(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 1, 1));
    EXPECT_TRUE(segmentHitsBox({-1, 0.5, 0.5}, {2, 0.5, 0.5}, box));
    EXPECT_FALSE(segmentHitsBox({-1, 0.5, 1.5}, {2, 0.5, 1.5}, box));
    EXPECT_FALSE(segmentHitsBox({-2, 0.5, 0.5}, {-1, 0.5, 0.5}, box));
    EXPECT_TRUE(segmentHitsBox({0.5, 0.5, 0.5}, {0.6, 0.6, 0.6}, box));
    std::vector<SynthPart> parts{{box, 3}};
    EXPECT_FALSE(lineOfSight(parts, {-1, 0.5, 0.5}, {2, 0.5, 0.5}));
    EXPECT_TRUE(lineOfSight(parts, {-1, 0.5, 0.5}, {2, 0.5, 0.5}, 3));
}

}  // namespace
}  // namespace proreff
