#include "core/io/dtype.h"

namespace proreff {

std::string shapeString(const std::vector<size_t>& shape) {
    std::string s = "[";
    for (size_t i = 0; i < shape.size(); ++i) {
        if (i > 0) s += ", ";
        s += std::to_string(shape[i]);
    }
    return s + "]";
}

size_t itemSize(DType dtype) {
    switch (dtype) {
        case DType::I8:
        case DType::U8:
        case DType::Bool:
            return 1;
        case DType::F16:
        case DType::I16:
        case DType::U16:
            return 2;
        case DType::F32:
        case DType::I32:
        case DType::U32:
            return 4;
        case DType::F64:
        case DType::I64:
        case DType::U64:
            return 8;
    }
    return 0;
}

const char* dtypeName(DType dtype) {
    switch (dtype) {
        case DType::F16:
            return "float16";
        case DType::F32:
            return "float32";
        case DType::F64:
            return "float64";
        case DType::I8:
            return "int8";
        case DType::I16:
            return "int16";
        case DType::I32:
            return "int32";
        case DType::I64:
            return "int64";
        case DType::U8:
            return "uint8";
        case DType::U16:
            return "uint16";
        case DType::U32:
            return "uint32";
        case DType::U64:
            return "uint64";
        case DType::Bool:
            return "bool";
    }
    return "?";
}

const char* npyDescr(DType dtype) {
    switch (dtype) {
        case DType::F16:
            return "<f2";
        case DType::F32:
            return "<f4";
        case DType::F64:
            return "<f8";
        case DType::I8:
            return "|i1";
        case DType::I16:
            return "<i2";
        case DType::I32:
            return "<i4";
        case DType::I64:
            return "<i8";
        case DType::U8:
            return "|u1";
        case DType::U16:
            return "<u2";
        case DType::U32:
            return "<u4";
        case DType::U64:
            return "<u8";
        case DType::Bool:
            return "|b1";
    }
    return "?";
}

}  // namespace proreff
