#pragma once
#include <cstdint>
#include <vector>

#include "core/vec3.hpp"

namespace hf {

// Grain state as a structure of arrays, all in double precision.
// Hot arrays (position .. torque) are touched every step; radius, mass and the
// inverses are read every step but written only when grains are added,
// removed or re-ordered; id is cold bookkeeping.
//
// Index i is a storage slot and changes when grains are re-ordered or removed;
// id is the grain's permanent name (0..N-1 in sampling order, never reused).
struct Particles {
  std::vector<Vec3> position;
  std::vector<Vec3> velocity;
  std::vector<Vec3> angular_velocity;
  std::vector<Vec3> force;
  std::vector<Vec3> torque;
  std::vector<double> radius;
  std::vector<double> mass;
  std::vector<double> inv_mass;
  std::vector<double> inv_inertia;  // solid sphere: I = 2/5 m r^2
  std::vector<std::uint32_t> id;

  std::size_t size() const { return position.size(); }
  bool empty() const { return position.empty(); }

  // Appends a solid sphere of the given diameter and density, at rest unless
  // velocities are given; its id is the next unused one.
  void add(const Vec3& x, double diameter, double density = 1.0, const Vec3& v = Vec3::Zero(),
           const Vec3& w = Vec3::Zero());

  // Keeps only the slots for which keep[i] is true, preserving their order.
  void compact(const std::vector<char>& keep);

  // Re-orders slots: new slot k holds old slot order[k]. order is a permutation.
  void permute(const std::vector<std::uint32_t>& order);

  double total_mass() const;
  Vec3 total_momentum() const;
  double kinetic_energy() const;  // translational + rotational

  std::uint32_t next_id = 0;  // ids handed out so far
};

}  // namespace hf
