#pragma once
// The SynthHouse presets: which buildings `proreff generate --preset NAME` makes.
//   tiny:    3 small buildings (train, val, test; the val one has 2 floors), ~10-20 viewpoints
//   default: 7 buildings: 3 train and 1 val of 1-2 floors and ~20-30 viewpoints, 3 test houses
//            of real size (2, 3 and 3 floors; 83, 117 and 100 viewpoints at seed 1)
//   paper:   20 train, 6 val, 20 test; mostly large houses of 2-4 floors
#include <cstdint>
#include <string>
#include <vector>

#include "core/synthhouse/building_spec.h"

namespace proreff {

/// The plans of a preset, the seeds derived from `seed`. Throws UsageError listing the known
/// names for an unknown one.
std::vector<BuildingPlan> presetPlan(const std::string& name, uint64_t seed);

/// "tiny", "default", "paper".
std::vector<std::string> presetNames();

}  // namespace proreff
