#pragma once
// The ground height of every floor, as the ProReFF agent's semantic map uses it (floorHeights of
// SemanticMapOptions): shared by the agent and the studio's whole-cloud cell scores.
#include <vector>

namespace proreff {

/// Ground z per floor: the median camera z of the floor's viewpoints minus cameraHeight, made
/// ascending (a floor never lies below the one under it; one without viewpoints takes the one
/// below's, 0 for the lowest). floors[i] is viewpoint i's floor (0 = lowest; a viewpoint past
/// the end of floors is on floor 0). At least one floor is returned.
std::vector<double> floorGrounds(const std::vector<double>& cameraZ, const std::vector<int>& floors,
                                 double cameraHeight);

/// The floor a height `z` lies on: the highest floor f with z >= grounds[f] - slack (`grounds`
/// ascending, as floorGrounds() returns them), as the semantic map assigns its points to floors;
/// 0 when z lies below every floor, `grounds` is empty or z is NaN.
int floorAtHeight(const std::vector<double>& grounds, double z, double slack);

}  // namespace proreff
