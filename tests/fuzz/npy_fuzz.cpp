// libFuzzer target: parseNpy on arbitrary bytes must either succeed or throw DataError; an
// accepted array re-encoded with npyHeader() must parse back to the same dtype, shape and data.
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "core/errors.h"
#include "core/io/npy.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace proreff;
    try {
        const NpyArray a = parseNpy({data, size}, "fuzz");
        std::vector<uint8_t> again = npyHeader(a.dtype(), a.shape());
        const auto* bytes = static_cast<const uint8_t*>(a.data());
        again.insert(again.end(), bytes, bytes + a.byteSize());
        const NpyArray b = parseNpy(again, "again");
        if (b.dtype() != a.dtype() || b.shape() != a.shape() || b.byteSize() != a.byteSize())
            std::abort();
        if (a.byteSize() > 0 && std::memcmp(a.data(), b.data(), a.byteSize()) != 0) std::abort();
        if (a.dtype() == DType::F16 || a.dtype() == DType::F32 || a.dtype() == DType::F64)
            (void)a.toFloats();
    } catch (const DataError&) {
    }
    return 0;
}
