#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products

namespace hf {
// Eigen's Vector3d is 24 bytes with no alignment requirement, so it packs
// densely in std::vector and needs no aligned allocator.
using Vec3 = Eigen::Vector3d;
}  // namespace hf
