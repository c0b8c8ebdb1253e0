#include "walls/hopper_walls.hpp"

#include <cmath>
#include <filesystem>
#include <limits>
#include <stdexcept>
#include <numbers>

#include "walls/analytic_cone_wall.hpp"
#include "walls/hopper_mesh_rims.hpp"
#include "walls/plane_wall.hpp"

namespace hf {

std::string resolve_mesh_path(const std::string& path) {
  namespace fs = std::filesystem;
  if (fs::path(path).is_absolute() || fs::exists(path)) return path;
  const fs::path in_source = fs::path(HOPPERFLOW_SOURCE_DIR) / path;
  return fs::exists(in_source) ? in_source.string() : path;
}

Hopper Hopper::cone(double outlet_diameter, double angle_degrees, double height) {
  Hopper h;
  h.outlet_radius_ = 0.5 * outlet_diameter;
  h.angle_ = angle_degrees;
  h.top_ = height;
  h.inlet_radius_ = h.outlet_radius_ + height / std::tan(angle_degrees * std::numbers::pi / 180.0);
  const double a = h.outlet_radius_, b = h.inlet_radius_;
  h.volume_ = std::numbers::pi * height / 3.0 * (a * a + a * b + b * b);
  return h;
}

Hopper Hopper::mesh(const std::string& path, double smooth_angle_degrees) {
  auto wall = std::make_shared<MeshWall>("hopper", load_mesh(path), smooth_angle_degrees);
  const auto& v = wall->mesh().vertices;
  double zmin = v[0].z(), zmax = v[0].z();
  for (const auto& p : v) zmin = std::min(zmin, p.z()), zmax = std::max(zmax, p.z());
  const double scale = 1e-6 * std::max(1.0, zmax - zmin);
  if (std::abs(zmin) > scale)
    throw std::runtime_error("mesh '" + path + "': its outlet (lowest z) must be at z = 0, it is at z = " +
                             std::to_string(zmin));
  check_open_only_at_rims(wall->mesh(), path, zmin, zmax, scale);
  Hopper h;
  h.mesh_ = wall;
  h.smooth_angle_ = smooth_angle_degrees;
  h.top_ = zmax;
  h.outlet_radius_ = std::numeric_limits<double>::infinity();
  for (const auto& p : v) {
    const double rho = std::hypot(p.x(), p.y());
    if (p.z() < zmin + scale) h.outlet_radius_ = std::min(h.outlet_radius_, rho);
    if (p.z() > zmax - scale) h.inlet_radius_ = std::max(h.inlet_radius_, rho);
  }
  if (!(h.inlet_radius_ > 0) || !(h.outlet_radius_ > 0))
    throw std::runtime_error("mesh '" + path + "': not an open hopper around the z axis (outlet or inlet radius 0)");
  // Volume from the radial profile (a surface of revolution is assumed for this estimate only).
  const int levels = 400;
  for (int k = 0; k < levels; ++k) {
    const double z = (k + 0.5) * zmax / levels;
    const double r = h.radius_at(z);
    h.volume_ += std::numbers::pi * r * r * zmax / levels;
  }
  return h;
}

Hopper Hopper::from_config(const Config& c) {
  const std::string mesh = c.str("hopper.mesh");
  if (mesh.empty()) return cone(c.real("hopper.outlet_diameter"), c.real("hopper.angle"), c.real("hopper.height"));
  const std::string path = resolve_mesh_path(mesh);
  try {
    return Hopper::mesh(path, c.real("hopper.mesh_smooth_angle"));
  } catch (const std::exception& e) {
    throw ConfigError("config: hopper.mesh = '" + mesh + "': " + e.what() +
                      " (accepted: an existing OBJ or STL file, e.g. geometry/reference_cone.obj)");
  }
}

std::unique_ptr<Wall> Hopper::wall() const {
  if (mesh_) return std::make_unique<MeshWall>("hopper", mesh_->mesh(), smooth_angle_);
  return std::make_unique<AnalyticConeWall>("hopper", outlet_radius_, angle_, top_);
}

std::unique_ptr<Wall> Hopper::plug() { return std::make_unique<PlaneWall>("plug", Vec3::Zero(), Vec3(0, 0, 1)); }

std::unique_ptr<Wall> Hopper::extension(double z_top) const {
  return std::make_unique<AnalyticConeWall>("fill_extension", inlet_radius_, 90.0, z_top, top_);
}

double Hopper::radius_at(double z) const {
  if (!mesh_) return outlet_radius_ + z / std::tan(angle_ * std::numbers::pi / 180.0);
  // Bisection for the first wall crossing along +x from the axis.
  double lo = 0, hi = 2 * inlet_radius_ + 2 * outlet_radius_ + top_;
  if (!mesh_->segment_crosses(Vec3(0, 0, z), Vec3(hi, 0, z))) return 0;
  for (int it = 0; it < 60; ++it) {
    const double mid = 0.5 * (lo + hi);
    (mesh_->segment_crosses(Vec3(0, 0, z), Vec3(mid, 0, z)) ? hi : lo) = mid;
  }
  return lo;
}

bool Hopper::holds(const Vec3& x, double clearance) const {
  if (x.z() < clearance) return false;
  const double rho = std::hypot(x.x(), x.y());
  // Above the inlet: inside the extension cylinder (its bottom rim is the inlet rim).
  if (x.z() >= top_) return rho < inlet_radius_ - clearance;
  if (!mesh_) {
    // Inside the cone and at least `clearance` from its meridian segment (the rims included).
    const AnalyticConeWall cone("", outlet_radius_, angle_, top_);
    return rho < cone.radius_at(x.z()) && (x - cone.closest_point(x)).norm() >= clearance;
  }
  return !mesh_->segment_crosses(Vec3(0, 0, x.z()), x) && std::isinf(mesh_->distance(x, clearance));
}

bool Hopper::beyond_wall(const Vec3& x) const {
  if (!(x.z() >= 0 && x.z() <= top_)) return false;
  if (!mesh_) return std::hypot(x.x(), x.y()) >= radius_at(x.z());
  return mesh_->segment_crosses(Vec3(0, 0, x.z()), x);
}

}  // namespace hf
