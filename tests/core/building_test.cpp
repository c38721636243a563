// One building loader (core/world/building.h) for the studio and the search: viewpoints, the
// .house when present and each viewpoint's floor (the house's levels, else inferred), with the
// errors the readers give for an unknown scan or a missing connectivity file.
#include <gtest/gtest.h>

#include "core/errors.h"
#include "core/world/building.h"
#include "search_test_world.h"

using namespace proreff;
using namespace proreff::test;

namespace {

/// Four viewpoints on each of two floors (floor heights 0 and 3 m).
SearchTestWorld twoFloors(const std::filesystem::path& root) {
    SearchTestWorld w(root);
    for (int f = 0; f < 2; ++f)
        for (int i = 0; i < 4; ++i) w.addViewpoint(2.0 * i, 0, 3.0 * f);
    for (int i = 0; i < 7; ++i) w.link(i, i + 1);
    w.addObject("kettle", {1, 0, 0.9}, 0);
    w.addObject("bed", {1, 0, 3.9}, 1);
    return w;
}

}  // namespace

TEST(Building, ReadsViewpointsHouseAndFloors) {
    TempDir dir;
    twoFloors(dir.path() / "data").write();
    const Building b = loadBuilding(dir.path() / "data", "mini");
    ASSERT_EQ(b.viewpoints.size(), 8u);
    EXPECT_TRUE(b.hasHouse);
    EXPECT_EQ(b.house.levels.size(), 2u);
    ASSERT_EQ(b.floors.size(), 8u);
    for (size_t i = 0; i < 8; ++i) EXPECT_EQ(b.floors[i], i < 4 ? 0 : 1) << i;
}

TEST(Building, WithoutAHouseTheFloorsAreInferred) {
    TempDir dir;
    twoFloors(dir.path() / "data").write(false);
    const Building b = loadBuilding(dir.path() / "data", "mini");
    EXPECT_FALSE(b.hasHouse);
    EXPECT_TRUE(b.house.objects.empty());
    ASSERT_EQ(b.floors.size(), 8u);
    for (size_t i = 0; i < 8; ++i) EXPECT_EQ(b.floors[i], i < 4 ? 0 : 1) << i;
}

TEST(Building, AnUnknownScanOrAMissingGraphIsNamed) {
    TempDir dir;
    twoFloors(dir.path() / "data").write();
    EXPECT_THROW(loadBuilding(dir.path() / "data", "nope"), UsageError);
    std::filesystem::remove(connectivityPath(dir.path() / "data", "mini"));
    try {
        loadBuilding(dir.path() / "data", "mini");
        FAIL() << "no error for a missing connectivity file";
    } catch (const DataError& e) {
        EXPECT_NE(std::string(e.what()).find("mini_connectivity.json"), std::string::npos)
            << e.what();
    }
}
