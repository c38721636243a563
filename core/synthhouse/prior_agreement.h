#pragma once
// How well the stand-in text encoders' language prior (core/features/language_prior.h) agrees
// with the generator's placement rules (Catalogue::categoryRoomPrior): the two category x room
// matrices of the target categories (each row: weights summing to 1), compared cell by cell.
// Reported by `proreff calibration`; a value near 1 would mean the text query reads the
// generator's table.
#include <cstddef>
#include <string>
#include <vector>

#include "core/features/language_prior.h"

namespace proreff {

struct PriorAgreement {
    std::vector<std::string> categories;  ///< the catalogue's targets, catalogue order
    std::vector<std::string> rooms;       ///< the catalogue's room codes
    double correlation = 0;               ///< Pearson correlation of the two matrices' cells
    double meanRowCosine = 0;             ///< mean over categories of the rows' cosine
    size_t placed = 0;                    ///< (category, room) cells the generator uses
    size_t written = 0;                   ///< cells the language prior uses
    size_t shared = 0;                    ///< cells both use
    size_t missing = 0;                   ///< cells the generator uses and the prior does not know
    size_t spurious = 0;                  ///< cells of the prior the generator never uses
};

/// The agreement of `prior` (default: the stand-ins' languagePrior()) with the built-in catalogue.
PriorAgreement measurePriorAgreement(const LanguagePrior& prior = languagePrior());

}  // namespace proreff
