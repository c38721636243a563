#include "core/geometry/marker_spread.h"

#include <algorithm>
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
    // Box of a mark at p: [p.x - r, p.x + r] x [p.y - r, p.y + r + label]. A mark moved to just
    // above another is a whole box height from it up to rounding, which must not count as a meet
    // (it did once, and the loop never ended).
    const float slack = 1e-3f * height;
    const auto meets = [&](const Eigen::Vector2f& a, const Eigen::Vector2f& b) {
        return std::abs(a.x() - b.x()) < width && std::abs(a.y() - b.y()) < height - slack;
    };
    std::vector<Eigen::Vector2f> out = at;
    std::vector<int> placed;
    for (int i : sequence) {
        Eigen::Vector2f p = at[size_t(i)];
        // Each move is strictly upwards, to just above a placed mark: at most one move per mark.
        for (size_t moves = 0, moved = 1; moved && moves <= placed.size(); ++moves) {
            moved = 0;
            for (int j : placed)
                if (meets(p, out[size_t(j)])) {
                    p.y() = std::min(p.y(), out[size_t(j)].y() - height);
                    moved = 1;
                }
        }
        out[size_t(i)] = p;
        placed.push_back(i);
    }
    return out;
}

}  // namespace proreff
