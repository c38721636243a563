#pragma once
// Builds the parts (boxes and cylinders) and the support surfaces of one object from its
// category's shape, its size and where it stands.
#include <Eigen/Core>

#include "core/synthhouse/catalogue.h"
#include "core/synthhouse/scene.h"

namespace proreff {

/// An object of `category` (catalogue index) whose footprint is centred on `base` (x, y) and
/// whose bottom rests at base.z(). `size` = width across `facing`, depth along it, height;
/// `facing` must be one of +-x, +-y. All parts lie inside the footprint and [z, z + height].
SceneObject shapeObject(int category, const Eigen::Vector3d& size, const Eigen::Vector3d& base,
                        const Eigen::Vector2d& facing, const Eigen::Vector3f& color);

/// The world footprint of an object of that size and facing centred on (x, y).
Rect footprintOf(const Eigen::Vector2d& center, const Eigen::Vector3d& size,
                 const Eigen::Vector2d& facing);

}  // namespace proreff
