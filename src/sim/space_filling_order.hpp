#pragma once
#include <cstdint>
#include <span>
#include <vector>

#include "core/vec3.hpp"

namespace hf {

// A permutation of slots along a Morton (Z-order) curve of cells `cell` wide,
// so that grains near in space sit near in memory and the pair loop's
// gathers stay in cache. Ties keep slot order, so the result is deterministic.
std::vector<std::uint32_t> morton_order(std::span<const Vec3> position, double cell);

}  // namespace hf
