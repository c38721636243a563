// Objects of generated buildings: resting on supports, placed by the co-occurrence rules (often,
// not always), look-alikes together, viewpoints on free floor, goal viewpoints for targets.
#include <gtest/gtest.h>

#include <map>
#include <set>

#include "core/synthhouse/catalogue.h"
#include "core/synthhouse/visibility.h"
#include "synthhouse_test_util.h"

namespace proreff {
namespace {

const std::vector<SynthBuilding>& buildings() {
    static const std::vector<SynthBuilding> b = testing::generatePreset("paper", 77, 24);
    return b;
}

std::string catName(const SynthBuilding& b, int object) {
    return synthCatalogue()
        .categories[static_cast<size_t>(b.house.objects[static_cast<size_t>(object)].category)]
        .name;
}

std::string roomCode(const SynthBuilding& b, int object) {
    return b.house.regions[static_cast<size_t>(b.house.objects[static_cast<size_t>(object)].region)]
        .label;
}

Eigen::AlignedBox3d boxOf(const HouseObject& o) {
    const Eigen::Vector3d h = (o.axis0 * o.radii.x()).cwiseAbs() +
                              (o.axis1 * o.radii.y()).cwiseAbs() +
                              Eigen::Vector3d(0, 0, o.radii.z());
    return Eigen::AlignedBox3d(o.center - h, o.center + h);
}

TEST(SynthObjects, EveryObjectRestsExactlyOnItsSupport) {
    for (const auto& b : buildings()) {
        std::vector<std::vector<const SynthPart*>> partsOf(b.house.objects.size());
        for (const auto& p : b.parts) partsOf[static_cast<size_t>(p.object)].push_back(&p);
        for (size_t o = 0; o < b.house.objects.size(); ++o) {
            if (b.objectInfo[o].structural) continue;
            const int s = b.objectInfo[o].support;
            ASSERT_GE(s, 0) << catName(b, static_cast<int>(o)) << " floats";
            const Eigen::AlignedBox3d box = boxOf(b.house.objects[o]);
            bool rests = false;
            for (const SynthPart* p : partsOf[static_cast<size_t>(s)])
                if (std::abs(p->box.max().z() - box.min().z()) < 1e-9 &&
                    p->box.min().x() <= box.center().x() && box.center().x() <= p->box.max().x() &&
                    p->box.min().y() <= box.center().y() && box.center().y() <= p->box.max().y())
                    rests = true;
            EXPECT_TRUE(rests) << catName(b, static_cast<int>(o)) << " on " << catName(b, s);
            EXPECT_EQ(b.objectInfo[o].level, b.objectInfo[static_cast<size_t>(s)].level);
        }
    }
}

TEST(SynthObjects, CoOccurrenceRulesHoldOftenButNotAlways) {
    int kettles = 0, kettlesByStove = 0, pillows = 0, pillowsOnBedOrSofa = 0, monitors = 0,
        monitorsOnDesk = 0, towels = 0, towelsInBath = 0, remotes = 0, remotesLiving = 0, pots = 0,
        potsOnStove = 0;
    for (const auto& b : buildings()) {
        std::vector<int> stoves;
        for (size_t o = 0; o < b.house.objects.size(); ++o)
            if (catName(b, static_cast<int>(o)) == "stove") stoves.push_back(static_cast<int>(o));
        for (size_t o = 0; o < b.house.objects.size(); ++o) {
            const std::string n = catName(b, static_cast<int>(o));
            const int sup = b.objectInfo[o].support;
            const std::string supName = sup >= 0 ? catName(b, sup) : "";
            const std::string room = roomCode(b, static_cast<int>(o));
            if (n == "kettle") {
                ++kettles;
                bool near = false;
                for (int s : stoves)
                    near = near || (b.house.objects[static_cast<size_t>(s)].center.head<2>() -
                                    b.house.objects[o].center.head<2>())
                                           .norm() < 1.0;
                kettlesByStove += near && room == "k";
            } else if (n == "pillow") {
                ++pillows;
                pillowsOnBedOrSofa +=
                    supName == "bed" || supName == "sofa" || supName == "armchair";
            } else if (n == "monitor") {
                ++monitors;
                monitorsOnDesk += supName == "desk";
            } else if (n == "towel") {
                ++towels;
                towelsInBath += room == "a" || room == "t" || room == "j";
            } else if (n == "remote") {
                ++remotes;
                remotesLiving += room == "l" || room == "f";
            } else if (n == "pot") {
                ++pots;
                potsOnStove += supName == "stove";
            }
        }
    }
    auto often = [](int hit, int all, double lo, const char* what) {
        ASSERT_GT(all, 5) << what;
        EXPECT_GE(hit, lo * all) << what << ": " << hit << " of " << all;
        EXPECT_LT(hit, all) << what << ": the rule must not always hold";
    };
    often(kettlesByStove, kettles, 0.5, "kettles within 1 m of a stove in a kitchen");
    often(pillowsOnBedOrSofa, pillows, 0.7, "pillows on beds or sofas");
    often(monitorsOnDesk, monitors, 0.7, "monitors on desks");
    often(towelsInBath, towels, 0.5, "towels in bathrooms and laundries");
    often(remotesLiving, remotes, 0.6, "remotes in living rooms");
    often(potsOnStove, pots, 0.4, "pots on the stove");
}

TEST(SynthObjects, LookAlikesAppearTogether) {
    int tables = 0, mixed = 0;
    for (const auto& b : buildings()) {
        std::map<int, std::set<std::string>> onSupport;
        for (size_t o = 0; o < b.house.objects.size(); ++o) {
            const std::string n = catName(b, static_cast<int>(o));
            if (n == "cup" || n == "mug" || n == "bowl" || n == "vase")
                onSupport[b.objectInfo[o].support].insert(n);
        }
        for (const auto& [s, names] : onSupport) {
            ++tables;
            mixed += names.size() >= 2;
        }
    }
    EXPECT_GT(tables, 20);
    EXPECT_GE(mixed, 0.3 * tables) << "cup / mug / bowl / vase share their tables";
}

TEST(SynthObjects, SomeObjectsAreInUnusualRooms) {
    const Catalogue& cat = synthCatalogue();
    std::map<std::string, std::set<std::string>> usual;
    for (const auto& r : cat.rules)
        for (const auto& room : r.rooms) usual[r.category].insert(room);
    int small = 0, unusual = 0;
    for (const auto& b : buildings())
        for (size_t o = 0; o < b.house.objects.size(); ++o) {
            const std::string n = catName(b, static_cast<int>(o));
            if (!b.objectInfo[o].target || !usual.count(n)) continue;
            ++small;
            unusual += !usual[n].count(roomCode(b, static_cast<int>(o)));
        }
    EXPECT_GT(unusual, 0);
    EXPECT_LT(unusual, 0.15 * small);
}

TEST(SynthObjects, ViewpointsStandOnFreeFloor) {
    for (const auto& b : buildings())
        for (size_t v = 0; v < b.viewpoints.size(); ++v) {
            const Eigen::Vector3d c = b.viewpoints[v].position();
            const double floor = c.z() - b.viewpoints[v].height;
            for (const SynthPart& p : b.parts) {
                const auto& info = b.objectInfo[static_cast<size_t>(p.object)];
                const std::string n = catName(b, p.object);
                if (n == "floor" || n == "ceiling") continue;
                if (n == "stairs" && b.viewpointOnStairs[v]) continue;  // the next steps ahead
                if (p.box.max().z() <= floor + 1e-6 || p.box.min().z() >= c.z()) continue;
                // Nothing stands within 0.15 m of the camera's vertical between floor and camera.
                const double dx = std::max({p.box.min().x() - c.x(), 0.0, c.x() - p.box.max().x()});
                const double dy = std::max({p.box.min().y() - c.y(), 0.0, c.y() - p.box.max().y()});
                // Links keep 0.2 m clear; the walk grid's 5 cm cells allow a little less.
                EXPECT_GT(std::hypot(dx, dy), 0.15) << b.scan << " viewpoint " << v << " in " << n
                                                    << (info.structural ? " (structure)" : "");
            }
        }
}

TEST(SynthObjects, TargetsHaveGoalViewpointsAndSmallOnesAreSeenOnlyFromNearby) {
    int targets = 0, withGoal = 0, smallSeenFar = 0, smallAll = 0;
    for (const auto& b : buildings()) {
        for (size_t o = 0; o < b.house.objects.size(); ++o) {
            if (!b.objectInfo[o].target) continue;
            ++targets;
            const auto goals = visibleFromViewpoints(b, static_cast<int>(o));
            withGoal += !goals.empty();
            if (b.house.objects[o].radii.maxCoeff() < 0.06) {
                ++smallAll;
                smallSeenFar += visibleFromViewpoints(b, static_cast<int>(o), 100.0).size() >
                                0.5 * b.viewpoints.size();
            }
        }
    }
    EXPECT_GE(withGoal, 0.95 * targets) << withGoal << " of " << targets;
    EXPECT_GT(smallAll, 50);
    EXPECT_LT(smallSeenFar, 0.05 * smallAll);
}

TEST(SynthObjects, TargetsOnOtherFloorsExist) {
    int multi = 0, withTargetsOnUpper = 0;
    for (const auto& b : buildings()) {
        if (b.house.levels.size() < 2) continue;
        ++multi;
        bool upper = false;
        for (size_t o = 0; o < b.house.objects.size(); ++o)
            upper = upper || (b.objectInfo[o].target && b.objectInfo[o].level > 0);
        withTargetsOnUpper += upper;
    }
    EXPECT_GT(multi, 0);
    EXPECT_EQ(withTargetsOnUpper, multi);
}

}  // namespace
}  // namespace proreff
