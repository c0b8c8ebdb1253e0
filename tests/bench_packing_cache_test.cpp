// Contract of the bench's packing cache: a packing read back from the cache is
// the generated one bit for bit (positions, diameters, masses, ids, the box),
// so a run that reads it times the very grains a run that generated them did.
#include <gtest/gtest.h>

#include "bench/packing_cache.hpp"
#include "temp_dir.hpp"

namespace hf::bench {
namespace {

void expect_same(const Packing& a, const Packing& b) {
  ASSERT_EQ(a.grains.size(), b.grains.size());
  EXPECT_EQ(a.grains.position, b.grains.position);
  EXPECT_EQ(a.grains.radius, b.grains.radius);
  EXPECT_EQ(a.grains.mass, b.grains.mass);
  EXPECT_EQ(a.grains.inv_inertia, b.grains.inv_inertia);
  EXPECT_EQ(a.grains.id, b.grains.id);
  EXPECT_EQ(a.box_min, b.box_min);
  EXPECT_EQ(a.box_max, b.box_max);
  EXPECT_EQ(a.volume_fraction, b.volume_fraction);
}

TEST(PackingCache, ReadBackIsTheGeneratedPackingBitForBit) {
  TempDir dir("packing_cache");
  const Packing generated = dense_packing(600, 0.4, 7);
  const Packing first = cached_dense_packing(600, 0.4, 7, dir.path.string());   // generates and writes
  const Packing second = cached_dense_packing(600, 0.4, 7, dir.path.string());  // reads
  expect_same(generated, first);
  expect_same(generated, second);
  EXPECT_TRUE(std::filesystem::exists(dir.file("dense_600_0.40000000000000002_7.csv")));
}

TEST(PackingCache, AnotherSeedIsAnotherFile) {
  TempDir dir("packing_cache");
  const Packing a = cached_dense_packing(300, 0.4, 1, dir.path.string());
  const Packing b = cached_dense_packing(300, 0.4, 2, dir.path.string());
  EXPECT_NE(a.grains.position, b.grains.position);
  expect_same(b, dense_packing(300, 0.4, 2));
}

}  // namespace
}  // namespace hf::bench
