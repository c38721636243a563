#pragma once
// Which annotated object and region of a .house a world point lies in (the studio's pick
// inspector), and the Matterport3D names of the region codes.
#include <Eigen/Core>
#include <string>

#include "core/matterport/house.h"

namespace proreff {

/// Metres from `p` to the object's oriented box (0 inside it).
double boxDistance(const HouseObject& object, const Eigen::Vector3d& p);
/// Whether `p` lies inside the object's oriented box grown by `margin` metres on every side.
bool insideBox(const HouseObject& object, const Eigen::Vector3d& p, double margin = 0);

/// Index into house.objects of the smallest object whose oriented box, grown by `margin`
/// metres, holds `p`; -1 when none does.
int objectAt(const House& house, const Eigen::Vector3d& p, double margin = 0.05);
/// Index into house.regions of the smallest region whose box holds `p`; -1 when none does.
int regionAt(const House& house, const Eigen::Vector3d& p);
/// "kitchen" for "k", "bathroom" for "a" ... (Matterport3D's region codes); the code itself when
/// it is not one of them.
std::string regionName(const std::string& code);

}  // namespace proreff
