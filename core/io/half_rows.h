#pragma once
// The validity test of float16 embedding rows, shared by the feature-cloud check and the semantic
// map: a row is bad when a value is NaN or infinite (exponent all ones) or every value is a
// (signed) zero. Integer operations only, compiled to vectorise (core/CMakeLists.txt).
#include <cstddef>
#include <cstdint>

namespace proreff {

/// The first bad row of the n rows of `dim` float16 values (n when none); `zero` (when given)
/// says whether that row is all zeros (else it holds a NaN or infinity).
size_t firstBadHalfRow(const uint16_t* rows, size_t n, size_t dim, bool* zero = nullptr);

}  // namespace proreff
