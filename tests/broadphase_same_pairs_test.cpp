// Contract of src/broadphase: every strategy, after filter_and_sort_pairs,
// yields exactly the pairs an O(N^2) scan finds, on polydisperse packings and
// across repeated calls on one object with moved, removed, added and
// re-ordered grains.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <numeric>
#include <stdexcept>

#include "bench/packing_generator.hpp"
#include "broadphase/broadphase.hpp"
#include "broadphase/cell_list_broadphase.hpp"
#include "broadphase/neighbor_list.hpp"

namespace hf {
namespace {

constexpr double kSkin = 0.2;

// The exact answer, written independently of the library: all i < j closer
// than r_i + r_j + skin, sorted by (i, j).
std::vector<CandidatePair> reference_pairs(const Particles& g, double skin) {
  std::vector<CandidatePair> out;
  for (std::uint32_t i = 0; i < g.size(); ++i)
    for (std::uint32_t j = i + 1; j < g.size(); ++j) {
      const double reach = g.radius[i] + g.radius[j] + skin;
      if ((g.position[i] - g.position[j]).squaredNorm() < reach * reach) out.push_back({i, j});
    }
  return out;
}

std::vector<CandidatePair> strategy_pairs(Broadphase& bp, const Particles& g) {
  std::vector<CandidatePair> raw, exact;
  bp.find_pairs({g.position, g.radius, g.id, 0.5 * kSkin}, raw);
  for (const auto& c : raw) {
    EXPECT_LT(c.i, c.j);
    EXPECT_LT(c.j, g.size());
  }
  filter_and_sort_pairs(g, kSkin, raw, exact);
  return exact;
}

struct Lcg {  // the test's own reproducible moves
  std::uint64_t s;
  double uniform() {
    s = s * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(s >> 11) * 0x1.0p-53;
  }
};

void move_all(Particles& g, double amplitude, Lcg& rng) {
  for (auto& x : g.position) x += amplitude * Vec3(2 * rng.uniform() - 1, 2 * rng.uniform() - 1, 2 * rng.uniform() - 1);
}

void remove_fraction(Particles& g, double fraction, Lcg& rng) {
  std::vector<char> keep(g.size());
  for (auto& k : keep) k = rng.uniform() >= fraction;
  g.compact(keep);
}

void shuffle_slots(Particles& g, Lcg& rng) {
  std::vector<std::uint32_t> order(g.size());
  std::iota(order.begin(), order.end(), 0u);
  for (std::size_t k = order.size(); k > 1; --k)
    std::swap(order[k - 1], order[static_cast<std::size_t>(rng.uniform() * k)]);
  g.permute(order);
}

void add_grains(Particles& g, std::size_t count, const Vec3& lo, const Vec3& hi, Lcg& rng) {
  for (std::size_t k = 0; k < count; ++k)
    g.add(lo + (hi - lo).cwiseProduct(Vec3(rng.uniform(), rng.uniform(), rng.uniform())), 0.3 + 1.5 * rng.uniform());
}

BroadphaseOptions options(const std::string& strategy, const bench::Packing& p) {
  BroadphaseOptions o;
  o.strategy = strategy;
  o.world_min = p.box_min - Vec3::Constant(20);
  o.world_max = p.box_max + Vec3::Constant(20);
  return o;
}

// One broadphase object through a sequence of calls, each checked against the reference:
// first build; all grains moved; 1 % removed, slots shuffled, moved (incremental
// paths); 30 % removed and 5 % added (sweep-and-prune reloads); 2 % added and a few
// grains jumping several diameters.
void check_sequence(const std::string& strategy, std::size_t n, double cov, std::uint64_t seed) {
  SCOPED_TRACE(strategy + " n=" + std::to_string(n) + " cov=" + std::to_string(cov));
  const bench::Packing p = bench::dense_packing(n, cov, seed);
  auto bp = make_broadphase(options(strategy, p));
  Particles g = p.grains;
  Lcg rng{seed};
  auto check = [&](const char* stage) {
    SCOPED_TRACE(stage);
    const auto expected = reference_pairs(g, kSkin);
    ASSERT_FALSE(expected.empty());
    EXPECT_EQ(strategy_pairs(*bp, g), expected);
  };
  check("first call");
  move_all(g, 0.4 * kSkin, rng);
  check("all moved");
  remove_fraction(g, 0.01, rng);
  shuffle_slots(g, rng);
  move_all(g, 0.4 * kSkin, rng);
  check("1% removed, slots shuffled");
  remove_fraction(g, 0.3, rng);
  add_grains(g, n / 20, p.box_min, p.box_max, rng);
  move_all(g, 0.4 * kSkin, rng);
  check("30% removed, 5% added");
  add_grains(g, n / 50, p.box_min, p.box_max, rng);
  for (std::size_t k = 0; k < g.size(); k += 97) g.position[k] += Vec3(3.0, -2.0, 2.5);
  check("2% added, some jumped");
}

// Shared by the strategies' runs: generating a 20,000-grain packing takes a second.
const bench::Packing& large_packing(std::size_t n, double cov) {
  static std::map<std::pair<std::size_t, double>, bench::Packing> cache;
  auto it = cache.find({n, cov});
  if (it == cache.end()) it = cache.emplace(std::make_pair(n, cov), bench::dense_packing(n, cov, 21)).first;
  return it->second;
}

class SamePairs : public ::testing::TestWithParam<std::string> {};

TEST_P(SamePairs, MonodisperseSequence) { check_sequence(GetParam(), 2000, 0.0, 11); }
TEST_P(SamePairs, Cov40Sequence) { check_sequence(GetParam(), 2000, 0.4, 12); }
TEST_P(SamePairs, Cov80Sequence) { check_sequence(GetParam(), 2000, 0.8, 13); }

// The largest sample: one build and one update per COV (brute force, O(N^2) per
// call in Bullet, only at 5,000).
TEST_P(SamePairs, LargePackings) {
  const std::size_t n = GetParam() == "brute" ? 5000 : 20000;
  for (double cov : {0.0, 0.4, 0.8}) {
    SCOPED_TRACE("cov " + std::to_string(cov));
    const bench::Packing& p = large_packing(n, cov);
    auto bp = make_broadphase(options(GetParam(), p));
    Particles g = p.grains;
    EXPECT_EQ(strategy_pairs(*bp, g), reference_pairs(g, kSkin));
    Lcg rng{5};
    move_all(g, 0.3 * kSkin, rng);
    EXPECT_EQ(strategy_pairs(*bp, g), reference_pairs(g, kSkin));
  }
}

TEST_P(SamePairs, NoGrainsAndOneGrain) {
  const bench::Packing p = bench::dense_packing(1, 0.0, 1);
  auto bp = make_broadphase(options(GetParam(), p));
  Particles none;
  EXPECT_TRUE(strategy_pairs(*bp, none).empty());
  EXPECT_TRUE(strategy_pairs(*bp, p.grains).empty());
  Particles two = p.grains;
  two.add(p.grains.position[0] + Vec3(1.05, 0, 0), 1.0);  // gap 0.05 < skin
  EXPECT_EQ(strategy_pairs(*bp, two), (std::vector<CandidatePair>{{0, 1}}));
}

INSTANTIATE_TEST_SUITE_P(AllStrategies, SamePairs, ::testing::Values("dbvt", "sap", "grid", "brute"),
                         [](const auto& info) { return info.param; });

TEST(SamePairs, EveryListedStrategyIsTested) {
  const std::vector<std::string_view> tested = {"dbvt", "sap", "grid", "brute"};
  for (auto s : broadphase_strategies()) EXPECT_NE(std::find(tested.begin(), tested.end(), s), tested.end()) << s;
}

// Sweep and prune clamps boxes outside its world bounds to them: more pairs, never fewer.
TEST(SamePairs, SweepAndPruneGrainsOutsideWorldBounds) {
  const bench::Packing p = bench::dense_packing(3000, 0.4, 7);
  BroadphaseOptions o;
  o.strategy = "sap";
  const Vec3 mid = 0.5 * (p.box_min + p.box_max);
  o.world_min = mid - 0.2 * (p.box_max - p.box_min);
  o.world_max = mid + 0.2 * (p.box_max - p.box_min);
  auto bp = make_broadphase(o);
  EXPECT_EQ(strategy_pairs(*bp, p.grains), reference_pairs(p.grains, kSkin));
}

// At COV 80 % (size ratio ~ 50) the cell list splits into levels; monodisperse stays one grid.
TEST(SamePairs, CellListLevelsFollowSizeRatio) {
  CellListBroadphase grid;
  std::vector<CandidatePair> raw;
  const bench::Packing mono = bench::dense_packing(500, 0.0, 3);
  grid.find_pairs({mono.grains.position, mono.grains.radius, mono.grains.id, 0.5 * kSkin}, raw);
  EXPECT_EQ(grid.levels(), 1u);
  const bench::Packing wide = bench::dense_packing(2000, 0.8, 3);
  grid.find_pairs({wide.grains.position, wide.grains.radius, wide.grains.id, 0.5 * kSkin}, raw);
  EXPECT_GT(grid.levels(), 2u);
}

TEST(SamePairs, UnknownStrategyNamesItself) {
  BroadphaseOptions o;
  o.strategy = "octree";
  try {
    make_broadphase(o);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("octree"), std::string::npos);
  }
}

}  // namespace
}  // namespace hf
