#include "core/particles.hpp"

#include <cmath>
#include <numbers>

namespace hf {

void Particles::add(const Vec3& x, double diameter, double density, const Vec3& v, const Vec3& w) {
  const double r = 0.5 * diameter;
  const double m = density * std::numbers::pi * diameter * diameter * diameter / 6.0;
  position.push_back(x);
  velocity.push_back(v);
  angular_velocity.push_back(w);
  force.push_back(Vec3::Zero());
  torque.push_back(Vec3::Zero());
  radius.push_back(r);
  mass.push_back(m);
  inv_mass.push_back(1.0 / m);
  inv_inertia.push_back(1.0 / (0.4 * m * r * r));
  id.push_back(next_id++);
}

namespace {
template <class T>
void compact_one(std::vector<T>& a, const std::vector<char>& keep) {
  std::size_t k = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (keep[i]) a[k++] = a[i];
  a.resize(k);
}
template <class T>
void permute_one(std::vector<T>& a, const std::vector<std::uint32_t>& order, std::vector<T>& scratch) {
  scratch.resize(a.size());
  for (std::size_t k = 0; k < order.size(); ++k) scratch[k] = a[order[k]];
  a.swap(scratch);
}
}  // namespace

void Particles::compact(const std::vector<char>& keep) {
  compact_one(position, keep);
  compact_one(velocity, keep);
  compact_one(angular_velocity, keep);
  compact_one(force, keep);
  compact_one(torque, keep);
  compact_one(radius, keep);
  compact_one(mass, keep);
  compact_one(inv_mass, keep);
  compact_one(inv_inertia, keep);
  compact_one(id, keep);
}

void Particles::permute(const std::vector<std::uint32_t>& order) {
  std::vector<Vec3> sv;
  std::vector<double> sd;
  std::vector<std::uint32_t> su;
  permute_one(position, order, sv);
  permute_one(velocity, order, sv);
  permute_one(angular_velocity, order, sv);
  permute_one(force, order, sv);
  permute_one(torque, order, sv);
  permute_one(radius, order, sd);
  permute_one(mass, order, sd);
  permute_one(inv_mass, order, sd);
  permute_one(inv_inertia, order, sd);
  permute_one(id, order, su);
}

double Particles::total_mass() const {
  double m = 0;
  for (double mi : mass) m += mi;
  return m;
}

Vec3 Particles::total_momentum() const {
  Vec3 p = Vec3::Zero();
  for (std::size_t i = 0; i < size(); ++i) p += mass[i] * velocity[i];
  return p;
}

double Particles::kinetic_energy() const {
  double e = 0;
  for (std::size_t i = 0; i < size(); ++i)
    e += 0.5 * mass[i] * velocity[i].squaredNorm() +
         0.5 * angular_velocity[i].squaredNorm() / inv_inertia[i];
  return e;
}

}  // namespace hf
