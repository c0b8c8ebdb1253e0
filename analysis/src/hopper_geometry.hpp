#pragma once
#include <map>
#include <string>

namespace hf::analysis {

// The conical hopper as the analysis sees it, from /config: outlet of diameter L at z = 0, wall at
// `angle` degrees to the horizontal, inlet (initial free surface) at z = H.
struct HopperGeometry {
  double outlet_diameter = 10;  // L (unit: D)
  double angle_deg = 70;        // wall angle to the horizontal (degrees)
  double height = 64;           // H (unit: D)

  double wall_radius(double z) const;  // r_wall(z) = L/2 + z / tan(angle)
  bool inside(double r, double z) const { return z > 0 && z < height && r < wall_radius(z); }
  double half_plane_area() const;      // area of the r-z section 0 < z < H, 0 < r < r_wall(z)

  // Reads hopper.outlet_diameter, hopper.angle, hopper.height; throws std::invalid_argument naming
  // the key, the value and the accepted range.
  static HopperGeometry from_config(const std::map<std::string, std::string>& config);
};

}  // namespace hf::analysis
