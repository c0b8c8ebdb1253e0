#include "walls/hopper_mesh_rims.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <utility>

#include "core/vec3_text.hpp"

namespace hf {

void check_open_only_at_rims(const TriangleMesh& m, const std::string& path, double zmin, double zmax,
                             double tol) {
  // Vertices by position: an OBJ may repeat a vertex under two indices, which is no hole.
  std::map<Vec3, std::uint32_t, VertexLess> first_index;
  std::vector<std::uint32_t> same(m.vertices.size());
  for (std::size_t k = 0; k < m.vertices.size(); ++k)
    same[k] = first_index.try_emplace(m.vertices[k], static_cast<std::uint32_t>(k)).first->second;
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> uses;
  for (const auto& t : m.triangles)
    for (int e = 0; e < 3; ++e) {
      const std::uint32_t a = same[t[e]], b = same[t[(e + 1) % 3]];
      ++uses[{std::min(a, b), std::max(a, b)}];
    }
  auto on_rim = [&](const Vec3& a, const Vec3& b) {
    return (std::abs(a.z() - zmin) <= tol && std::abs(b.z() - zmin) <= tol) ||
           (std::abs(a.z() - zmax) <= tol && std::abs(b.z() - zmax) <= tol);
  };
  std::size_t holes = 0;
  std::pair<std::uint32_t, std::uint32_t> first{0, 0};
  for (const auto& [edge, n] : uses)
    if (n == 1 && !on_rim(m.vertices[edge.first], m.vertices[edge.second]) && holes++ == 0) first = edge;
  if (holes == 0) return;
  throw std::runtime_error("mesh '" + path + "': open edge from " + fmt(m.vertices[first.first]) + " to " +
                           fmt(m.vertices[first.second]) + " is on neither the outlet rim (z = " + fmt(zmin) +
                           ") nor the inlet rim (z = " + fmt(zmax) + "), a hole in the wall (" + std::to_string(holes) +
                           (holes == 1 ? " such edge" : " such edges") +
                           "); accepted: a surface open only at its outlet and inlet");
}

}  // namespace hf
