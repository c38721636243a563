#include "core/features/patch_cells.h"

namespace proreff {

int countCellInstances(const cv::Mat& instance, int rows, int cols, int r, int c,
                       std::vector<CellCount>& out) {
    out.clear();
    const auto [y0, y1] = cellRange(r, rows, instance.rows);
    const auto [x0, x1] = cellRange(c, cols, instance.cols);
    for (int y = y0; y < y1; ++y) {
        const uint16_t* row = instance.ptr<uint16_t>(y);
        int x = x0;
        while (x < x1) {
            const uint16_t id = row[x];
            int run = 1;
            while (x + run < x1 && row[x + run] == id) ++run;
            x += run;
            CellCount* hit = nullptr;
            for (auto& e : out)
                if (e.id == id) {
                    hit = &e;
                    break;
                }
            if (hit)
                hit->count += run;
            else
                out.push_back({id, run});
        }
    }
    return (y1 - y0) * (x1 - x0);
}

}  // namespace proreff
