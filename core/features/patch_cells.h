#pragma once
// The partition of an image into the cells of a patch grid, shared by the stand-in encoders, the
// calibration and the depth unprojection: cell i of n over `size` pixels spans
// [floor(i * size / n), floor((i + 1) * size / n)).
#include <cstdint>
#include <opencv2/core.hpp>
#include <utility>
#include <vector>

namespace proreff {

/// Pixel range [begin, end) of cell `i` of `n` cells over `size` pixels.
inline std::pair<int, int> cellRange(int i, int n, int size) {
    return {int(int64_t(i) * size / n), int(int64_t(i + 1) * size / n)};
}

struct CellCount {
    uint16_t id = 0;  ///< instance id
    int count = 0;    ///< pixels of that id in the cell
};

/// Counts the ids of a CV_16UC1 instance image inside cell (r, c) of a rows x cols grid into
/// `out` (cleared first; ids in order of first appearance). Returns the cell's pixel count.
int countCellInstances(const cv::Mat& instance, int rows, int cols, int r, int c,
                       std::vector<CellCount>& out);

}  // namespace proreff
