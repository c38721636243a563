#pragma once
// Element types and shapes of the arrays stored in `.npy` files (little-endian only).
#include <cstddef>
#include <cstdint>
#include <string>
#include <type_traits>
#include <vector>

namespace proreff {

enum class DType { F16, F32, F64, I8, I16, I32, I64, U8, U16, U32, U64, Bool };

/// Bytes per element (F16 -> 2, Bool -> 1).
size_t itemSize(DType dtype);
/// NumPy's name: "float16", "int32", "bool"...
const char* dtypeName(DType dtype);
/// NumPy's little-endian descr: "<f2", "|u1", "|b1"...
const char* npyDescr(DType dtype);

/// "[2, 3]"; "[]" for a 0-d array.
std::string shapeString(const std::vector<size_t>& shape);

/// True if T is the C++ element type of dtype. float16 values are their uint16_t bit patterns,
/// so uint16_t matches both F16 and U16.
template <class T>
constexpr bool holdsType(DType dtype) {
    using U = std::remove_cv_t<T>;
    switch (dtype) {
        case DType::F16:
            return std::is_same_v<U, uint16_t>;
        case DType::F32:
            return std::is_same_v<U, float>;
        case DType::F64:
            return std::is_same_v<U, double>;
        case DType::I8:
            return std::is_same_v<U, int8_t>;
        case DType::I16:
            return std::is_same_v<U, int16_t>;
        case DType::I32:
            return std::is_same_v<U, int32_t>;
        case DType::I64:
            return std::is_same_v<U, int64_t>;
        case DType::U8:
            return std::is_same_v<U, uint8_t>;
        case DType::U16:
            return std::is_same_v<U, uint16_t>;
        case DType::U32:
            return std::is_same_v<U, uint32_t>;
        case DType::U64:
            return std::is_same_v<U, uint64_t>;
        case DType::Bool:
            return std::is_same_v<U, bool>;
    }
    return false;
}

/// The DType a C++ element type is written as (uint16_t -> U16; use DType::F16 explicitly for
/// half bit patterns).
template <class T>
constexpr DType dtypeOf() {
    using U = std::remove_cv_t<T>;
    if constexpr (std::is_same_v<U, float>)
        return DType::F32;
    else if constexpr (std::is_same_v<U, double>)
        return DType::F64;
    else if constexpr (std::is_same_v<U, int8_t>)
        return DType::I8;
    else if constexpr (std::is_same_v<U, int16_t>)
        return DType::I16;
    else if constexpr (std::is_same_v<U, int32_t>)
        return DType::I32;
    else if constexpr (std::is_same_v<U, int64_t>)
        return DType::I64;
    else if constexpr (std::is_same_v<U, uint8_t>)
        return DType::U8;
    else if constexpr (std::is_same_v<U, uint16_t>)
        return DType::U16;
    else if constexpr (std::is_same_v<U, uint32_t>)
        return DType::U32;
    else if constexpr (std::is_same_v<U, uint64_t>)
        return DType::U64;
    else if constexpr (std::is_same_v<U, bool>)
        return DType::Bool;
    else
        static_assert(sizeof(U) == 0, "no DType for this element type");
}

}  // namespace proreff
