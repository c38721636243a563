#pragma once
// The `.npy` preamble and header dict: parsing and NumPy-exact formatting. Used by npy.cpp.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "core/io/dtype.h"

namespace proreff {

struct NpyHeader {
    DType dtype = DType::F32;
    std::vector<size_t> shape;
    size_t count = 0;       // product of shape
    size_t dataOffset = 0;  // bytes from the start of the file to the first element
};

/// Parses and validates the preamble and header of a `.npy` file held in bytes, and checks that
/// exactly count * itemSize bytes of data follow. Throws DataError(name, ...) on any problem.
NpyHeader parseNpyHeader(std::span<const uint8_t> bytes, const std::string& name);

/// NumPy's header (see npyHeader() in npy.h).
std::vector<uint8_t> formatNpyHeader(DType dtype, const std::vector<size_t>& shape);

/// Product of shape; throws DataError(name, ...) if it or its byte size overflows size_t.
size_t checkedCount(const std::vector<size_t>& shape, size_t itemBytes, const std::string& name);

}  // namespace proreff
