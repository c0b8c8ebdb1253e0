// The four-lane pair loop gives the same bits as the one-lane loop on contacts
// chosen to take every path of the law: new springs (zero), small and large
// tilts of the spring out of the tangent plane (series and exact rescaling),
// sticking and sliding, a separating contact whose normal force clamps to zero,
// pairs apart, crossing and in-block partners, and touching counts that are not
// multiples of four.
#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <vector>

#include "contact/pair_forces.hpp"

namespace hf {
namespace {

struct BlockState {
  std::vector<CandidatePair> pair;
  std::vector<PositionRadius> xr;
  std::vector<Vec3> v, w, shear;
  std::vector<ForceSums> sums, crossing_sums;
  std::vector<double> dashpot;
  std::vector<std::uint32_t> crossing_slot, touching_list;
  std::vector<std::uint8_t> spring_live;
  double stamp = 3.0;

  PairForceArrays arrays() {
    return {pair.data(),          xr.data(),           v.data(),
            w.data(),             dashpot.data(),      shear.data(),
            spring_live.data(),   sums.data(),         crossing_slot.data(),
            crossing_sums.data(), stamp,               touching_list.data()};
  }
};

// Grain 0 of each cluster touches grains 1..k around it; grains past `block_end`
// stand for a later block. Springs are set per pair to hit the law's branches.
BlockState make_state(std::size_t clusters, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  BlockState s;
  const int per_cluster = 7;
  for (std::size_t c = 0; c < clusters; ++c) {
    const Vec3 centre(10.0 * c, 0, 0);
    const auto first = static_cast<std::uint32_t>(s.xr.size());
    s.xr.push_back({centre, 0.5});
    for (int k = 1; k < per_cluster; ++k) {
      const Vec3 dir = Vec3(u(rng), u(rng), u(rng)).normalized();
      // Overlaps from 2% of the radius sum to apart by 5% (pairs within the skin only).
      const double gap = (k == per_cluster - 1) ? 0.05 : -0.02 * (1 + k % 3);
      const double r = 0.3 + 0.1 * k;
      s.xr.push_back({centre + (0.5 + r + gap) * dir, r});
      s.pair.push_back({first, first + k});
    }
  }
  const std::size_t n = s.xr.size();
  for (std::size_t g = 0; g < n; ++g) {
    s.v.push_back(Vec3(u(rng), u(rng), u(rng)));
    s.w.push_back(3.0 * Vec3(u(rng), u(rng), u(rng)));
  }
  const std::size_t np = s.pair.size();
  std::uint32_t nc = 0;
  for (std::size_t p = 0; p < np; ++p) {
    const Vec3 d = s.xr[s.pair[p].i].x - s.xr[s.pair[p].j].x;
    const Vec3 n_hat = d.normalized();
    const Vec3 t = n_hat.cross(Vec3(u(rng), u(rng), u(rng))).normalized();
    switch (p % 6) {
      case 0: s.shear.push_back(Vec3::Zero()); break;                          // a new contact
      case 1: s.shear.push_back(1e-6 * (t + 1e-4 * n_hat)); break;             // small tilt: series
      case 2: s.shear.push_back(1e-3 * (t + 0.3 * n_hat)); break;              // large tilt: exact
      case 3: s.shear.push_back(0.5 * t); break;                               // far past the cap: sliding
      case 4: s.shear.push_back(1e-5 * t); break;                              // sticking
      default: s.shear.push_back(2e-4 * (t + n_hat)); break;                   // e = 1/2
    }
    s.dashpot.push_back(30.0 + p);
    // Every third pair's partner lies in a later block, and so does the apart pair's.
    const bool crossing = p % 3 == 0 || p % 6 == 5;
    s.crossing_slot.push_back(crossing ? nc++ : PairContacts::kNotCrossing);
  }
  // A separating pair whose dashpot outweighs the spring: F_n clamps to zero.
  s.v[s.pair[1].i] = Vec3(0, 0, 0);
  s.v[s.pair[1].j] = -500.0 * (s.xr[s.pair[1].i].x - s.xr[s.pair[1].j].x);
  s.sums.assign(n, ForceSums{{0.25, -0.5, 1.0, 0.0}, {-1.0, 0.125, 0.0, 0.0}});
  for (const Vec3& sp : s.shear) s.spring_live.push_back(sp.squaredNorm() > 0);
  s.touching_list.assign(np, 0);
  s.crossing_sums.assign(nc, ForceSums{{7.0, 7.0, 7.0, 7.0}, {7.0, 7.0, 7.0, 7.0}});  // stale: stamp 7
  return s;
}

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

TEST(PairForcesLanes, FourLanesGiveTheBitsOfOneLane) {
  if (!pair_forces_lanes4_available()) GTEST_SKIP() << "this CPU has no AVX2: only the one-lane law runs here";
  const ContactLaw law{1e5, 1e5, 0.2, 0.4};
  // 1..6 clusters of 6 pairs, 5 touching each: 5, 10, ..., 30 touching (every remainder mod 4).
  for (std::size_t clusters = 1; clusters <= 6; ++clusters) {
    BlockState one = make_state(clusters, 11 + clusters), four = one;
    const auto np = static_cast<std::uint32_t>(one.pair.size());
    set_pair_forces_scalar(true);
    const std::size_t touching_one = add_block_pair_forces(law, 1e-5, one.arrays(), 0, np);
    set_pair_forces_scalar(false);
    ASSERT_TRUE(pair_forces_use_lanes4());
    const std::size_t touching_four = add_block_pair_forces(law, 1e-5, four.arrays(), 0, np);

    EXPECT_EQ(touching_one, 5 * clusters);
    EXPECT_EQ(touching_four, touching_one);
    EXPECT_TRUE(same_bits(four.shear, one.shear)) << clusters;
    EXPECT_TRUE(same_bits(four.sums, one.sums)) << clusters;
    EXPECT_TRUE(same_bits(four.crossing_sums, one.crossing_sums)) << clusters;
  }
}

// The cases above reach the paths they are meant to: the forces are not all
// alike, a sliding spring is cut back to the Coulomb cap, the apart pair's
// spring is released, and only touching crossing pairs stamp their slots.
TEST(PairForcesLanes, CraftedContactsReachTheirPaths) {
  const ContactLaw law{1e5, 1e5, 0.2, 0.4};
  BlockState s = make_state(1, 12);
  const auto np = static_cast<std::uint32_t>(s.pair.size());
  const std::vector<Vec3> before = s.shear;
  add_block_pair_forces(law, 1e-5, s.arrays(), 0, np);
  EXPECT_EQ(s.shear[5], Vec3::Zero());                // pair 5 is apart
  EXPECT_LT(s.shear[3].norm(), 0.5 * before[3].norm());  // cut back to mu F_n / k_t
  EXPECT_EQ(s.shear[1], Vec3::Zero());                // F_n clamped to 0: cap 0
  EXPECT_EQ(touching_count(s.sums[0]), 5);
  // Crossing pairs 0 and 3 touch, pair 5 is apart (slots 0, 1, 2).
  ASSERT_EQ(s.crossing_sums.size(), 3u);
  EXPECT_EQ(s.crossing_sums[0].t[3], s.stamp);
  EXPECT_EQ(s.crossing_sums[1].t[3], s.stamp);
  EXPECT_EQ(s.crossing_sums[1].f[3], 1.0);
  EXPECT_EQ(s.crossing_sums[2].t[3], 7.0);
}

}  // namespace
}  // namespace hf
