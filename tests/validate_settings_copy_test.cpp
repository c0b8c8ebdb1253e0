// Contract: copying a contact law into the settings keeps every field. Fails
// with GCC 12.2 at -march=native on znver3 (-DHOPPERFLOW_NATIVE=ON on this
// machine; the default is OFF because of it): the SLP vectoriser folds
// `wall_law = grain_law` after `grain_law = ContactLaw{1e5, 1e5, 0, 0}` into a
// broadcast of 1e5, so the wall law gets damping 1e5 and friction 1e5
// (reproducer in docs/VALIDATION.md). The elastic-gas and momentum cases of
// hopperflow validate build their settings this way.
#include <gtest/gtest.h>

#include "sim/simulation.hpp"

namespace hf {
namespace {

TEST(SettingsCopy, WallLawCopiedFromGrainLawKeepsEveryField) {
  SimulationSettings s;
  s.grain_law = ContactLaw{1e5, 1e5, 0.0, 0.0};
  s.wall_law = s.grain_law;
  EXPECT_EQ(s.wall_law.kn, 1e5);
  EXPECT_EQ(s.wall_law.kt, 1e5);
  EXPECT_EQ(s.wall_law.damping_ratio, 0.0);
  EXPECT_EQ(s.wall_law.friction, 0.0);
}

}  // namespace
}  // namespace hf
