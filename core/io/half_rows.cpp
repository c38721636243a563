#include "core/io/half_rows.h"

namespace proreff {

size_t firstBadHalfRow(const uint16_t* rows, size_t n, size_t dim, bool* zero) {
    for (size_t i = 0; i < n; ++i) {
        const uint16_t* row = rows + i * dim;
        uint16_t nonFinite = 0, any = 0;
        for (size_t k = 0; k < dim; ++k) {
            nonFinite |= uint16_t((row[k] & 0x7C00) == 0x7C00);
            any |= uint16_t(row[k] & 0x7FFF);
        }
        if (nonFinite || !any) {
            if (zero) *zero = !nonFinite;
            return i;
        }
    }
    return n;
}

}  // namespace proreff
