#pragma once
#include <cstdint>
#include <vector>

#include "core/vec3.hpp"

namespace hf {

// Tangential spring elongations of live contacts, keyed by grain ids (never
// by slots, which change at re-ordering and removal), sorted by key: the form
// in which history crosses pair-list rebuilds and checkpoints.
struct TangentialHistory {
  std::vector<std::uint64_t> pair_keys;  // pair_key(id_a, id_b)
  std::vector<Vec3> pair_shear;
  std::vector<std::uint64_t> wall_keys;  // wall_key(wall, touch, id)
  std::vector<Vec3> wall_shear;
};

inline std::uint64_t pair_key(std::uint32_t id_a, std::uint32_t id_b) {
  const std::uint64_t lo = id_a < id_b ? id_a : id_b, hi = id_a < id_b ? id_b : id_a;
  return (lo << 32) | hi;
}

inline std::uint64_t wall_key(std::uint32_t wall, std::uint32_t touch, std::uint32_t id) {
  return (static_cast<std::uint64_t>(wall) << 40) | (static_cast<std::uint64_t>(touch) << 32) | id;
}

}  // namespace hf
