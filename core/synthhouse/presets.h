#pragma once
// The SynthHouse presets: which buildings `proreff generate --preset NAME` makes.
//   tiny:    3 small buildings (train, val, test; the val one has 2 floors), ~10-20 viewpoints
//   default: 5 buildings (3 train, 1 val, 1 test), 1-2 floors, ~20-30 viewpoints each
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
