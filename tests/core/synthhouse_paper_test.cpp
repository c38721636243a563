// The paper preset against the real Matterport3D figures (the README's "SynthHouse: the embedded
// world"), and the graph invariants every building must keep. The preset is generated once per test
// process.
#include <gtest/gtest.h>

#include <set>

#include "core/synthhouse/catalogue.h"
#include "core/synthhouse/graph_figures.h"
#include "synthhouse_test_util.h"

namespace proreff {
namespace {

using testing::componentCount;
using testing::components;
using testing::paperBuildings;

void expectWithin(double value, double real, double share, const char* what) {
    EXPECT_GE(value, real * (1 - share)) << what << " = " << value << " vs real " << real;
    EXPECT_LE(value, real * (1 + share)) << what << " = " << value << " vs real " << real;
}

TEST(SynthPaper, GraphFiguresMatchTheRealData) {
    const auto& bs = paperBuildings();
    ASSERT_EQ(bs.size(), 46u);
    std::vector<const SynthBuilding*> ptr;
    for (const auto& b : bs) ptr.push_back(&b);
    const SynthGraphFigures f = graphFigures(ptr);
    std::cout << f.describe();
    expectWithin(f.edgeMean(), 2.27, 0.3, "edge length mean");
    expectWithin(f.edgeMedian(), 2.06, 0.3, "edge length median");
    expectWithin(f.edgeP90(), 3.83, 0.3, "edge length p90");
    expectWithin(f.degreeMean(), 4.06, 0.3, "degree mean");
    expectWithin(f.degreeMedian(), 4.0, 0.3, "degree median");
    expectWithin(f.cameraHeightMean, 1.49, 0.03, "camera height mean");
    expectWithin(f.viewpointsMedian(), 102, 0.4, "viewpoints per building median");
    double floors = 0;
    for (int x : f.floors) floors += x;
    // Real: (31*1 + 34*2 + 15*3 + 7*4 + 3*5) / 90 = 2.08 floors per building.
    expectWithin(floors / f.buildings, 187.0 / 90.0, 0.3, "floors per building");
}

TEST(SynthPaper, EveryBuildingIsConnectedAndFloorsJoinThroughStairs) {
    for (const auto& b : paperBuildings()) {
        EXPECT_EQ(componentCount(components(b)), 1) << b.scan;
        const size_t n = b.viewpoints.size();
        const int levels = static_cast<int>(b.house.levels.size());
        // Links between floors always involve a stairs viewpoint.
        for (size_t i = 0; i < n; ++i)
            for (size_t j = i + 1; j < n; ++j)
                if (b.viewpoints[i].unobstructed[j] && b.viewpointLevel[i] != b.viewpointLevel[j]) {
                    EXPECT_TRUE(b.viewpointOnStairs[i] || b.viewpointOnStairs[j]) << b.scan;
                }
        if (levels < 2) continue;
        int stairs = 0;
        for (size_t i = 0; i < n; ++i) stairs += b.viewpointOnStairs[i];
        EXPECT_GE(stairs, 2 * (levels - 1)) << "several viewpoints along every flight";
        // Without the stairs viewpoints the floors fall apart.
        std::vector<bool> skip(b.viewpointOnStairs.begin(), b.viewpointOnStairs.end());
        const auto comp = components(b, skip);
        std::set<std::pair<int, int>> levelComp;
        for (size_t i = 0; i < n; ++i)
            if (!skip[i]) levelComp.insert({b.viewpointLevel[i], comp[i]});
        std::set<int> comps;
        for (auto [l, c] : levelComp) comps.insert(c);
        EXPECT_EQ(comps.size(), static_cast<size_t>(levels)) << b.scan;
        // Every floor has viewpoints.
        std::set<int> seenLevels(b.viewpointLevel.begin(), b.viewpointLevel.end());
        EXPECT_EQ(seenLevels.size(), static_cast<size_t>(levels));
    }
}

TEST(SynthPaper, HasAtLeast24TargetCategoriesAndMultipleInstances) {
    std::map<std::string, int> count;
    const Catalogue& cat = synthCatalogue();
    for (const auto& b : paperBuildings())
        for (size_t o = 0; o < b.house.objects.size(); ++o)
            if (b.objectInfo[o].target)
                ++count[cat.categories[static_cast<size_t>(b.house.objects[o].category)].name];
    EXPECT_GE(count.size(), 24u);
    for (const auto& name : cat.targetCategories()) EXPECT_GE(count[name], 10) << name;
    // Common categories come several to a building.
    EXPECT_GT(count["book"], 3 * 46);
    EXPECT_GT(count["cup"], 46);
}

}  // namespace
}  // namespace proreff
