#pragma once
#include <cstdint>
#include <numbers>
#include <vector>

namespace hf::analysis {

// pi d^3 / 6: every reader of grains (frames, in-situ) computes it this way, so that both give the
// same bits.
inline double grain_volume(double diameter) { return std::numbers::pi / 6 * diameter * diameter * diameter; }

// One output frame's grains as structure of arrays (the analysis only needs these fields).
struct Frame {
  double time = 0;
  std::vector<std::uint32_t> id;
  std::vector<double> x, y, z;
  std::vector<double> vx, vy, vz;
  std::vector<double> coordination;  // grain-grain contacts
  std::vector<double> volume;        // pi d^3 / 6 from /grains/diameter[id]

  std::size_t size() const { return x.size(); }
  void resize(std::size_t n) {
    id.resize(n);
    for (auto* v : {&x, &y, &z, &vx, &vy, &vz, &coordination, &volume}) v->resize(n);
  }
};

}  // namespace hf::analysis
