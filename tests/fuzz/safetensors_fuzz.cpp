// libFuzzer target: SafeTensors::parse on arbitrary bytes must either succeed or throw DataError;
// every tensor of an accepted file lies inside the data and float tensors convert.
#include <cstdint>
#include <cstdlib>

#include "core/errors.h"
#include "core/io/safetensors.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace proreff;
    try {
        const SafeTensors st = SafeTensors::parse({data, size}, "fuzz");
        size_t total = 0;
        for (const auto& name : st.names()) {
            const TensorView t = st.tensor(name);
            total += t.bytes.size();
            if (t.dtype == TensorDType::F32 || t.dtype == TensorDType::F16 ||
                t.dtype == TensorDType::BF16) {
                std::vector<long> shape(t.shape.begin(), t.shape.end());
                if (st.floats(name, shape).size() != t.count()) std::abort();
            }
        }
        if (total > size) std::abort();
        (void)st.metadata();
    } catch (const DataError&) {
    }
    return 0;
}
