#pragma once
#include <cstdint>
#include <stdexcept>

#include <omp.h>

#include "sim/simulation.hpp"

namespace hf::validate {

// Cases of one to a few hundred grains run on one thread: results do not
// depend on the thread count (the determinism case checks it), and on a
// shared 2-core machine the OpenMP barriers of a small system cost far more
// than they save (the 2-grain cases ran 10-20x slower on 2 threads).
class SingleThread {
 public:
  SingleThread() : previous_(omp_get_max_threads()) { omp_set_num_threads(1); }
  ~SingleThread() { omp_set_num_threads(previous_); }
  SingleThread(const SingleThread&) = delete;
  SingleThread& operator=(const SingleThread&) = delete;

 private:
  int previous_;
};

// Slot of the grain with this id (slots move at re-ordering; ids do not).
inline std::size_t slot_of(const Simulation& sim, std::uint32_t id) {
  const auto& ids = sim.grains().id;
  for (std::size_t k = 0; k < ids.size(); ++k)
    if (ids[k] == id) return k;
  throw std::logic_error("validation probe: grain id not found");
}

// The three samples around a maximum refined by the vertex of their parabola:
// samples at t - dt, t, t + dt; returns the peak value (error O(dt^3)).
inline double parabolic_peak(double before, double at, double after) {
  const double curv = before - 2 * at + after;
  if (!(curv < 0)) return at;
  return at - (before - after) * (before - after) / (8 * curv);
}

}  // namespace hf::validate
