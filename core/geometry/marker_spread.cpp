#include "core/geometry/marker_spread.h"

#include <cmath>
#include <numeric>

namespace proreff {

std::vector<Eigen::Vector2f> spreadMarks(const std::vector<Eigen::Vector2f>& at, float radius,
                                         float labelHeight, const std::vector<int>& order,
                                         float gap) {
    std::vector<int> sequence = order;
    if (sequence.empty()) {
        sequence.resize(at.size());
        std::iota(sequence.begin(), sequence.end(), 0);
    }
    const float width = 2 * radius + gap, height = 2 * radius + labelHeight + gap;
    // Box of a mark at p: [p.x - r, p.x + r] x [p.y - r, p.y + r + label].
    const auto meets = [&](const Eigen::Vector2f& a, const Eigen::Vector2f& b) {
        return std::abs(a.x() - b.x()) < width && std::abs(a.y() - b.y()) < height;
    };
    std::vector<Eigen::Vector2f> out = at;
    std::vector<int> placed;
    for (int i : sequence) {
        Eigen::Vector2f p = at[size_t(i)];
        for (bool moved = true; moved;) {
            moved = false;
            for (int j : placed)
                if (meets(p, out[size_t(j)])) {
                    p.y() = out[size_t(j)].y() - height;
                    moved = true;
                }
        }
        out[size_t(i)] = p;
        placed.push_back(i);
    }
    return out;
}

}  // namespace proreff
