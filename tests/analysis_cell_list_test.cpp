// The analysis' cell list (neighbour_search.hpp): what a query around a point is offered.
#include <gtest/gtest.h>

#include <set>

#include "neighbour_search.hpp"

using namespace hf::analysis;

namespace {

// 27 grains one diameter apart around the origin, and one more at x = far.
Frame lattice_and_one_at(double far) {
  Frame f;
  for (int i = -1; i <= 1; ++i)
    for (int j = -1; j <= 1; ++j)
      for (int k = -1; k <= 1; ++k) {
        f.x.push_back(i), f.y.push_back(j), f.z.push_back(k);
      }
  f.x.push_back(far), f.y.push_back(0), f.z.push_back(0);
  const std::size_t n = f.x.size();
  f.id.resize(n), f.vx.assign(n, 0), f.vy.assign(n, 0), f.vz.assign(n, 0);
  f.coordination.assign(n, 0), f.volume.assign(n, 1);
  for (std::size_t g = 0; g < n; ++g) f.id[g] = static_cast<std::uint32_t>(g);
  return f;
}

std::multiset<double> candidates_x(const CellList& cells, double radius) {
  std::multiset<double> xs;
  cells.for_each_span(0, 0, 0, radius, [&](std::uint32_t b, std::uint32_t e) {
    for (std::uint32_t k = b; k < e; ++k) xs.insert(cells.grains().x[k]);
  });
  return xs;
}

}  // namespace

// Found by the run_contents fuzzer (docs/RELIABILITY.md): the grid's extent was an int before it
// was capped, undefined for a grain 1e300 away; on x86 the cast gave INT_MIN, the grid one cell
// wide, and every query was offered that grain. Capped in doubles, the stray grain sits in the
// grid's last cell and a query at the origin is offered the 27 and nothing else.
TEST(AnalysisCellList, AGrainFarAwayIsNoCandidateOfAQueryAmongTheOthers) {
  for (const double far : {1e300, -1e300, 1e6}) {
    CellList cells;
    cells.build(lattice_and_one_at(far), 2.0);
    const std::multiset<double> xs = candidates_x(cells, 1.8);
    EXPECT_EQ(xs.count(far), 0u) << "far = " << far;
    for (const double x : {-1.0, 0.0, 1.0}) EXPECT_EQ(xs.count(x), 9u) << "far = " << far << ", x = " << x;
  }
}

// The cell coordinates of grains and query points beyond the capped grid stay in it.
TEST(AnalysisCellList, AQueryFarOutsideTheGridVisitsOnlyItsEdgeCells) {
  CellList cells;
  cells.build(lattice_and_one_at(1e300), 2.0);
  std::size_t offered = 0;
  cells.for_each_span(1e300, 0, 0, 1.0, [&](std::uint32_t b, std::uint32_t e) {
    for (std::uint32_t k = b; k < e; ++k) {
      EXPECT_EQ(cells.grains().x[k], 1e300);
      ++offered;
    }
  });
  EXPECT_EQ(offered, 1u);
}
