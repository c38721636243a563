#include <gtest/gtest.h>

#include "tests/real_data.h"

#include <map>

#include "core/world/connectivity.h"
#include "core/world/floors.h"
#include "tests/core/world_test_util.h"

using namespace proreff;
using namespace proreff::test;

namespace {

/// `count` viewpoints on a floor at height z (camera 1.5 m above it), spread in x.
void addFloor(std::vector<Eigen::Vector3d>& positions, double z, int count, double jitter = 0.03) {
    for (int i = 0; i < count; ++i)
        positions.push_back({2.0 * i, 1.0, z + 1.5 + jitter * ((i % 3) - 1)});
}

}  // namespace

TEST(WorldFloors, ThreeFloorsWithStairsBetween) {
    std::vector<Eigen::Vector3d> p;
    addFloor(p, 3.0, 20);  // file order is not height order
    addFloor(p, 0.0, 30);
    addFloor(p, 6.1, 12);
    for (double z : {0.6, 1.2, 1.9, 2.5, 3.5, 4.2, 4.9, 5.6}) p.push_back({-3, 0, z + 1.5});
    const auto floors = inferFloors(makeViewpoints(p));
    ASSERT_EQ(floors.size(), p.size());
    for (int i = 0; i < 20; ++i) EXPECT_EQ(floors[i], 1);
    for (int i = 20; i < 50; ++i) EXPECT_EQ(floors[i], 0);
    for (int i = 50; i < 62; ++i) EXPECT_EQ(floors[i], 2);
    // stair viewpoints join the nearest floor
    EXPECT_EQ(std::vector<int>(floors.begin() + 62, floors.end()),
              (std::vector<int>{0, 0, 1, 1, 1, 1, 2, 2}));
    EXPECT_EQ(floorCount(floors), 3);
}

TEST(WorldFloors, UsesFloorHeightNotCameraHeight) {
    std::vector<Eigen::Vector3d> p;
    addFloor(p, 0.0, 10);
    addFloor(p, 0.0, 10);
    auto v = makeViewpoints(p);
    // Same floor, different camera heights: cameras 0.9 m apart still stand on one floor.
    for (int i = 10; i < 20; ++i) {
        v[i].pose(2, 3) += 0.9;
        v[i].height += 0.9;
    }
    EXPECT_EQ(floorCount(inferFloors(v)), 1);
}

TEST(WorldFloors, SplitLevelsMergeAndTinyGroupsDoNotMakeFloors) {
    std::vector<Eigen::Vector3d> p;
    addFloor(p, 0.0, 25);
    addFloor(p, 0.6, 15);  // split level: same floor
    addFloor(p, 3.2, 2);   // two viewpoints on a landing: too few for a floor of 42
    const auto floors = inferFloors(makeViewpoints(p));
    EXPECT_EQ(floorCount(floors), 1);
}

TEST(WorldFloors, ExcludedViewpointsJoinNearestFloorButDoNotMakeOne) {
    std::vector<Eigen::Vector3d> p;
    addFloor(p, 0.0, 10);
    addFloor(p, 2.8, 10);
    addFloor(p, 8.0, 10);
    auto v = makeViewpoints(p);
    for (int i = 20; i < 30; ++i) v[i].included = false;
    const auto floors = inferFloors(v);
    EXPECT_EQ(floors[0], 0);
    EXPECT_EQ(floors[10], 1);
    EXPECT_EQ(floors[25], 1);
    EXPECT_EQ(floorCount(floors), 2);
}

TEST(WorldFloors, DegenerateInputs) {
    EXPECT_TRUE(inferFloors({}).empty());
    EXPECT_EQ(inferFloors(makeViewpoints({{1, 2, 3}})), (std::vector<int>{0}));
    // too few viewpoints for any dense group: one floor
    EXPECT_EQ(inferFloors(makeViewpoints({{0, 0, 1.5}, {0, 0, 4.5}})), (std::vector<int>{0, 0}));
    auto none = makeViewpoints({{0, 0, 1.5}, {0, 0, 1.6}, {0, 0, 1.55}});
    for (auto& v : none) v.included = false;
    EXPECT_EQ(inferFloors(none), (std::vector<int>{0, 0, 0}));
}

TEST(WorldFloors, RealBuildingsHavePlausibleFloorCounts) {
    PROREFF_REQUIRE_REAL_DATA();
    std::map<int, int> histogram;
    for (const auto& file : realConnectivityFiles()) {
        const auto viewpoints = readConnectivity(file);
        const auto floors = inferFloors(viewpoints);
        ASSERT_EQ(floors.size(), viewpoints.size());
        const int count = floorCount(floors);
        EXPECT_GE(count, 1) << file;
        EXPECT_LE(count, 6) << file;
        // every floor holds at least 3 included viewpoints
        std::vector<int> perFloor(count, 0);
        for (size_t i = 0; i < floors.size(); ++i) perFloor[floors[i]] += viewpoints[i].included;
        for (int n : perFloor) EXPECT_GE(n, 3) << file;
        // floors are numbered from the lowest up
        std::vector<double> lowest(count, 1e9);
        for (size_t i = 0; i < floors.size(); ++i)
            lowest[floors[i]] =
                std::min(lowest[floors[i]], viewpoints[i].position().z() - viewpoints[i].height);
        for (int f = 1; f < count; ++f) EXPECT_LT(lowest[f - 1], lowest[f]) << file;
        ++histogram[count];
    }
    // Real distribution over all 90 buildings: 1:31 2:34 3:15 4:7 5:3 (72 here: ~25/27/12/6/2).
    EXPECT_NEAR(histogram[1], 25, 7);
    EXPECT_NEAR(histogram[2], 27, 7);
    EXPECT_NEAR(histogram[3], 12, 6);
    EXPECT_LE(histogram[4] + histogram[5] + histogram[6], 12);
    std::printf("[ figures  ] floors per building:");
    for (const auto& [floors, buildings] : histogram) std::printf(" %d:%d", floors, buildings);
    std::printf("\n");
}

TEST(WorldFloors, KnownRealBuildings) {
    PROREFF_REQUIRE_REAL_DATA();
    // 17DRP5sb8fy is a one-floor apartment; 1pXnuDYAj8r has two floors 3.5 m apart.
    EXPECT_EQ(floorCount(inferFloors(readConnectivity(realConnectivityFile("17DRP5sb8fy")))), 1);
    EXPECT_EQ(floorCount(inferFloors(readConnectivity(realConnectivityFile("1pXnuDYAj8r")))), 2);
}

TEST(WorldFloors, FromHouseLevels) {
    House house;
    HouseLevel upper, lower, attic;
    upper.boxMin = {0, 0, 2.9};
    upper.boxMax = {10, 10, 5.8};
    lower.boxMin = {0, 0, -0.1};
    lower.boxMax = {10, 10, 3.0};  // overlaps the upper level
    attic.boxMin = {0, 0, 6.5};
    attic.boxMax = {10, 10, 8.0};
    house.levels = {upper, attic, lower};
    const auto v = makeViewpoints({{1, 1, 1.5},     // floor 0.0 -> lower
                                   {1, 1, 4.45},    // floor 2.95: in both, closest bottom: upper
                                   {1, 1, 7.8},     // floor 6.3: between upper and attic -> attic
                                   {1, 1, 20.0},    // far above -> attic
                                   {1, 1, -1.0}});  // below everything -> lower
    EXPECT_EQ(floorsFromHouse(v, house), (std::vector<int>{0, 1, 2, 2, 0}));
    EXPECT_EQ(floorsFromHouse(v, House{}), inferFloors(v));
}
