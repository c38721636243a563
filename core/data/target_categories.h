#pragma once
// Which annotated categories are search targets.
#include <string>

#include "core/matterport/house.h"

namespace proreff {

/// SynthHouse data (`synth` = the folder holds synthhouse.json): the catalogue's categories flagged
/// `target`. Real data: every labelled category except the structural, unlabelled and catch-all
/// ones (mpcat40 void, wall, floor, ceiling, unlabeled, objects, misc; raw names unknown, remove).
bool isTargetCategory(const HouseCategory& category, bool synth);

/// The name a target of this category is asked by: SynthHouse the raw name ("kettle"); real
/// data its mpcat40 name ("chair" for "office chair"; the raw name when it has none).
std::string targetNameOf(const HouseCategory& category, bool synth);

}  // namespace proreff
