#include "sim/space_filling_order.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace hf {

namespace {
// Spreads the low 21 bits of v so that two zero bits separate each.
std::uint64_t spread_bits(std::uint64_t v) {
  v &= 0x1fffff;
  v = (v | v << 32) & 0x1f00000000ffffULL;
  v = (v | v << 16) & 0x1f0000ff0000ffULL;
  v = (v | v << 8) & 0x100f00f00f00f00fULL;
  v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
  v = (v | v << 2) & 0x1249249249249249ULL;
  return v;
}
}  // namespace

std::vector<std::uint32_t> morton_order(std::span<const Vec3> position, double cell) {
  const std::size_t n = position.size();
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  if (n == 0) return order;
  Vec3 lo = position[0];
  for (const auto& x : position) lo = lo.cwiseMin(x);
  std::vector<std::uint64_t> key(n);
  for (std::size_t k = 0; k < n; ++k) {
    std::uint64_t c[3];
    for (int a = 0; a < 3; ++a) {
      const double q = std::floor((position[k][a] - lo[a]) / cell);
      c[a] = static_cast<std::uint64_t>(std::clamp(q, 0.0, double((1 << 21) - 1)));
    }
    key[k] = spread_bits(c[0]) | spread_bits(c[1]) << 1 | spread_bits(c[2]) << 2;
  }
  std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return key[a] < key[b]; });
  return order;
}

}  // namespace hf
