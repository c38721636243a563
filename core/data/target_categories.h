#pragma once
// Which annotated categories are search targets.
#include "core/matterport/house.h"

namespace proreff {

/// SynthHouse data (`synth` = the folder holds synthhouse.json): the catalogue's categories flagged
/// `target`. Real data: every labelled category except the structural and unlabelled ones
/// (mpcat40 void, wall, floor, ceiling, unlabeled; raw names unknown, remove).
bool isTargetCategory(const HouseCategory& category, bool synth);

}  // namespace proreff
