#include "core/search/floor_grounds.h"

#include <algorithm>

namespace proreff {

std::vector<double> floorGrounds(const std::vector<double>& cameraZ, const std::vector<int>& floors,
                                 double cameraHeight) {
    auto floorOf = [&](size_t i) { return i < floors.size() ? std::max(floors[i], 0) : 0; };
    int count = 1;
    for (size_t i = 0; i < cameraZ.size(); ++i) count = std::max(count, floorOf(i) + 1);
    std::vector<std::vector<double>> z(static_cast<size_t>(count));
    for (size_t i = 0; i < cameraZ.size(); ++i)
        z[static_cast<size_t>(floorOf(i))].push_back(cameraZ[i]);
    std::vector<double> ground(static_cast<size_t>(count), 0.0);
    for (size_t f = 0; f < ground.size(); ++f) {
        if (!z[f].empty()) {
            std::nth_element(z[f].begin(), z[f].begin() + z[f].size() / 2, z[f].end());
            ground[f] = z[f][z[f].size() / 2] - cameraHeight;
        } else {
            ground[f] = f > 0 ? ground[f - 1] : 0.0;
        }
        if (f > 0) ground[f] = std::max(ground[f], ground[f - 1]);
    }
    return ground;
}

int floorAtHeight(const std::vector<double>& grounds, double z, double slack) {
    int floor = 0;
    for (size_t f = 0; f < grounds.size(); ++f)
        if (z >= grounds[f] - slack) floor = static_cast<int>(f);
    return floor;
}

}  // namespace proreff
