#include "walls/plane_wall.hpp"

#include <stdexcept>

namespace hf {

PlaneWall::PlaneWall(std::string name, const Vec3& point, const Vec3& normal)
    : name_(std::move(name)), point_(point), normal_(normal.normalized()) {
  if (!(normal.norm() > 0)) throw std::invalid_argument("plane wall '" + name_ + "': zero normal");
}

void PlaneWall::find_candidates(std::span<const Vec3> position, std::span<const double> radius, double pad,
                                WallCandidates& out) const {
  out.clear();
  for (std::size_t k = 0; k < position.size(); ++k)
    if (signed_distance(position[k]) < radius[k] + pad) {
      out.grain.push_back(static_cast<std::uint32_t>(k));
      out.piece_offset.push_back(0);
    }
}

void PlaneWall::find_touches(std::span<const Vec3> position, std::span<const double> radius,
                             const WallCandidates& c, std::vector<WallTouch>& touches,
                             std::vector<std::uint8_t>& count) const {
  const std::size_t n = c.grain.size();
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint32_t g = c.grain[k];
    const double overlap = radius[g] - signed_distance(position[g]);
    count[k] = overlap > 0 ? 1 : 0;
    if (overlap > 0) touches[k * kMaxWallTouches] = {normal_, overlap};
  }
}

}  // namespace hf
