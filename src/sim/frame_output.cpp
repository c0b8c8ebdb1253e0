#include "sim/frame_output.hpp"

namespace hf {

void FrameOutput::observe(std::uint64_t step, const Simulation& sim) {
  const double t = static_cast<double>(step) * dt_;
  const auto& coord = sim.coordination();
  // Before the first step no contacts have been counted yet.
  if (coord.size() == sim.grains().size())
    writer_.append_frame(t, sim.grains(), coord);
  else
    writer_.append_frame(t, sim.grains(), std::vector<std::uint16_t>(sim.grains().size(), 0));
}

}  // namespace hf
