#pragma once
#include <cstddef>
#include <cstdint>
#include <string>

#include "bench/packing_generator.hpp"

namespace hf::bench {

// dense_packing(n, cov, seed), kept in `dir` between processes: generating a
// million grains takes minutes, timing them a few seconds, and a benchmark that
// runs each N in a process of its own would otherwise pay it every time. The
// grains go to dir/dense_<n>_<cov>_<seed>.csv (write_grain_csv: round-trip
// precision, ids in slot order) and the box to the same name + ".box"
// (min and max corners, %.17g), so a read-back packing is bit for bit the
// generated one. An empty dir generates without keeping anything.
Packing cached_dense_packing(std::size_t n, double cov, std::uint64_t seed, const std::string& dir);

}  // namespace hf::bench
