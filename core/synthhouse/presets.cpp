#include "core/synthhouse/presets.h"

#include "core/errors.h"
#include "core/util/rng.h"

namespace proreff {

namespace {

BuildingSpec small(int floors) {
    BuildingSpec s;
    s.floors = floors;
    s.minWidth = floors > 1 ? 6.0 : 7.0;
    s.maxWidth = floors > 1 ? 6.5 : 8.0;
    s.minBand = floors > 1 ? 2.6 : 2.8;
    s.maxBand = floors > 1 ? 2.8 : 3.2;
    s.minHall = 1.2;
    s.maxHall = 1.3;
    // The stairwell makes a two-floor house at least 9.3 m long: sparser viewpoints keep it small.
    s.viewpointSpacing = floors > 1 ? 3.0 : 2.3;
    s.garageChance = 0.0;
    return s;
}

BuildingSpec medium(int floors) {
    BuildingSpec s;
    s.floors = floors;
    s.minWidth = floors > 1 ? 6.0 : 8.5;
    s.maxWidth = floors > 1 ? 7.0 : 9.5;
    s.minBand = floors > 1 ? 2.8 : 3.0;
    s.maxBand = floors > 1 ? 3.2 : 3.6;
    s.viewpointSpacing = floors > 1 ? 2.6 : 2.2;
    s.garageChance = 0.0;
    return s;
}

BuildingSpec large(int floors, Rng& rng) {
    BuildingSpec s;
    s.floors = floors;
    s.minWidth = 11.0;
    s.maxWidth = rng.chance(0.3) ? 17.0 : 14.5;
    s.minBand = 3.4;
    s.maxBand = 5.0;
    s.minHall = 1.3;
    s.maxHall = 1.8;
    s.garageChance = 0.3;
    return s;
}

uint64_t planSeed(uint64_t seed, uint64_t preset, size_t i) {
    return mix64(seed * 0x9E3779B97F4A7C15ull + preset * 1000003ull + i);
}

}  // namespace

std::vector<std::string> presetNames() {
    return {"tiny", "default", "paper"};
}

std::vector<BuildingPlan> presetPlan(const std::string& name, uint64_t seed) {
    std::vector<BuildingPlan> out;
    if (name == "tiny") {
        out.push_back({small(1), planSeed(seed, 1, 0), "train"});
        out.push_back({small(2), planSeed(seed, 1, 1), "val"});
        out.push_back({small(1), planSeed(seed, 1, 2), "test"});
    } else if (name == "default") {
        // Small train and val houses keep the shipped fields quick to train; the test houses
        // are of real size (the paper split's large houses), so the benchmark means something.
        const int floors[4] = {1, 2, 1, 2};
        const char* splits[4] = {"train", "train", "train", "val"};
        for (size_t i = 0; i < 4; ++i)
            out.push_back({medium(floors[i]), planSeed(seed, 2, i), splits[i]});
        Rng rng(planSeed(seed, 2, 999));
        const int testFloors[3] = {2, 3, 3};
        for (size_t i = 0; i < 3; ++i)
            out.push_back({large(testFloors[i], rng), planSeed(seed, 2, 4 + i), "test"});
    } else if (name == "paper") {
        Rng rng(planSeed(seed, 3, 999));
        for (size_t i = 0; i < 46; ++i) {
            const double u = rng.uniform();
            const int floors = u < 0.12 ? 1 : u < 0.50 ? 2 : u < 0.82 ? 3 : 4;
            const std::string split = i < 20 ? "train" : i < 26 ? "val" : "test";
            out.push_back({large(floors, rng), planSeed(seed, 3, i), split});
        }
    } else {
        throw UsageError("unknown SynthHouse preset '" + name + "' (known: tiny, default, paper)");
    }
    return out;
}

}  // namespace proreff
