#include "core/search/cell_points.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_map>

namespace proreff {

namespace {

/// Clamped to +-2^40 (NaN to -2^40): a huge or non-finite coordinate is a far square, never an
/// overflowing cast, and its neighbours' +-1 cannot overflow.
int64_t squareOf(float v, double size) {
    constexpr double kFar = double(int64_t(1) << 40);
    const double s = std::floor(double(v) / size);
    return static_cast<int64_t>(s >= -kFar ? std::min(s, kFar) : -kFar);
}

uint64_t packSquare(int64_t x, int64_t y) {
    return (static_cast<uint64_t>(x) << 32) ^ (static_cast<uint64_t>(y) & 0xffffffffu);
}

}  // namespace

std::vector<int> cellsOfPoints(const std::vector<Eigen::Vector3f>& centres, const float* positions,
                               size_t n, double cellSize) {
    std::vector<int> out(n, -1);
    if (centres.empty() || !(cellSize > 0)) return out;
    // A cell's square spans one grid square around its centre; a point can only lie in the squares
    // of cells whose centre falls in its own grid square or one of the 8 around it.
    std::unordered_map<uint64_t, std::vector<int>> bySquare;
    for (size_t c = 0; c < centres.size(); ++c)
        bySquare[packSquare(squareOf(centres[c].x(), cellSize), squareOf(centres[c].y(), cellSize))]
            .push_back(static_cast<int>(c));
    const float half = float(cellSize / 2);
    std::vector<int> candidates;
    for (size_t i = 0; i < n; ++i) {
        const Eigen::Map<const Eigen::Vector3f> p(positions + 3 * i);
        if (!p.allFinite()) continue;  // in no cell
        const int64_t sx = squareOf(p.x(), cellSize), sy = squareOf(p.y(), cellSize);
        candidates.clear();
        for (int64_t dx = -1; dx <= 1; ++dx)
            for (int64_t dy = -1; dy <= 1; ++dy)
                if (auto it = bySquare.find(packSquare(sx + dx, sy + dy)); it != bySquare.end())
                    candidates.insert(candidates.end(), it->second.begin(), it->second.end());
        std::sort(candidates.begin(), candidates.end());
        float bestDz = std::numeric_limits<float>::infinity();
        for (int c : candidates) {
            const Eigen::Vector3f& k = centres[static_cast<size_t>(c)];
            if (std::abs(p.x() - k.x()) > half || std::abs(p.y() - k.y()) > half) continue;
            const float dz = std::abs(p.z() - k.z());
            if (dz < bestDz) {
                bestDz = dz;
                out[i] = c;
            }
        }
    }
    return out;
}

std::vector<int> cellsOfPoints(const std::vector<Eigen::Vector3f>& centres,
                               const std::vector<Eigen::Vector3f>& points, double cellSize) {
    static_assert(sizeof(Eigen::Vector3f) == 3 * sizeof(float), "packed Vector3f expected");
    return cellsOfPoints(centres, points.empty() ? nullptr : points.front().data(), points.size(),
                         cellSize);
}

std::vector<Eigen::Vector3f> cellCentres(const std::vector<CellScore>& cells) {
    std::vector<Eigen::Vector3f> out;
    out.reserve(cells.size());
    for (const CellScore& c : cells) out.push_back(c.center);
    return out;
}

std::vector<std::vector<float>> pointCellScores(const std::vector<CellScore>& cells,
                                                const std::vector<int>& owner, size_t levels) {
    constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
    std::vector<std::vector<float>> out(levels, std::vector<float>(owner.size(), kNaN));
    for (size_t i = 0; i < owner.size(); ++i) {
        if (owner[i] < 0 || size_t(owner[i]) >= cells.size()) continue;
        const std::vector<double>& score = cells[size_t(owner[i])].score;
        for (size_t l = 0; l < std::min(levels, score.size()); ++l)
            if (std::isfinite(score[l])) out[l][i] = float(score[l]);
    }
    return out;
}

size_t scoreLevels(const std::vector<CellScore>& cells) {
    size_t levels = 0;
    for (const CellScore& c : cells) levels = std::max(levels, c.score.size());
    return levels;
}

}  // namespace proreff
