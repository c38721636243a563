#pragma once
// The stand-in text encoders' own idea of where things are: a "what people write about where
// things are" table of category -> (Matterport region code, weight), the room context a real
// vision-language model learns from internet text and photos. It is written independently of the
// SynthHouse generator's placement rules and then made deliberately imperfect by a fixed, seeded
// corruption (associations dropped, spurious rooms added), so a text query knows roughly, not
// exactly, where the generator put a category. The agreement with the generator is measured by
// `proreff calibration` (core/synthhouse/prior_agreement.h), never tuned to it.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace proreff {

/// category -> rooms with weights summing to 1, in table order.
using LanguagePrior =
    std::vector<std::pair<std::string, std::vector<std::pair<std::string, double>>>>;

struct LanguagePriorCorruption {
    uint64_t seed = 20240917;    ///< fixed: the prior is one "model", the same in every world
    double dropRate = 0.2;       ///< chance that an association is forgotten (one always stays)
    double spuriousRate = 0.35;  ///< chance per category of a room people wrongly associate
    double spuriousMin = 0.15, spuriousMax = 0.35;  ///< weight of that room before renormalising
};

/// The hand-written table before corruption (common-sense associations; not the generator's).
const LanguagePrior& writtenLanguagePrior();

/// The Matterport region codes the corruption may draw a spurious room from.
const std::vector<std::string>& languagePriorRoomCodes();

/// writtenLanguagePrior() with `corruption` applied, weights renormalised to 1 per category.
/// Deterministic for a given corruption. The default argument gives the stand-ins' prior.
LanguagePrior languagePrior(const LanguagePriorCorruption& corruption = {});

}  // namespace proreff
