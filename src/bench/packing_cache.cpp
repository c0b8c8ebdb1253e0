#include "bench/packing_cache.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "io/grain_csv.hpp"

namespace hf::bench {

Packing cached_dense_packing(std::size_t n, double cov, std::uint64_t seed, const std::string& dir) {
  if (dir.empty()) return dense_packing(n, cov, seed);
  char name[128];
  std::snprintf(name, sizeof name, "dense_%zu_%.17g_%llu", n, cov, static_cast<unsigned long long>(seed));
  const std::filesystem::path csv = std::filesystem::path(dir) / (std::string(name) + ".csv");
  const std::filesystem::path box = std::filesystem::path(dir) / (std::string(name) + ".box");
  if (std::filesystem::exists(csv) && std::filesystem::exists(box)) {
    Packing p;
    p.grains = read_grain_csv(csv.string());
    std::ifstream in(box);
    if (!(in >> p.box_min.x() >> p.box_min.y() >> p.box_min.z() >> p.box_max.x() >> p.box_max.y() >>
          p.box_max.z() >> p.volume_fraction))
      throw std::runtime_error("packing cache: unreadable box file " + box.string());
    if (p.grains.size() != n)
      throw std::runtime_error("packing cache: " + csv.string() + " holds " + std::to_string(p.grains.size()) +
                               " grains, not " + std::to_string(n));
    return p;
  }
  Packing p = dense_packing(n, cov, seed);
  std::filesystem::create_directories(dir);
  // The box first and the grains last: a packing whose csv exists is complete
  // unless the csv itself is cut short, which read_grain_csv's count check catches.
  {
    std::ofstream out(box);
    char line[256];
    std::snprintf(line, sizeof line, "%.17g %.17g %.17g %.17g %.17g %.17g %.17g\n", p.box_min.x(), p.box_min.y(),
                  p.box_min.z(), p.box_max.x(), p.box_max.y(), p.box_max.z(), p.volume_fraction);
    out << line;
  }
  write_grain_csv(csv.string(), p.grains, true);
  return p;
}

}  // namespace hf::bench
