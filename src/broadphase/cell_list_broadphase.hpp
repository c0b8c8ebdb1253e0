#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "broadphase/broadphase.hpp"

namespace hf {

// The classic DEM broadphase: grains binned by centre into a uniform grid
// (counting sort: count per cell, prefix sum, scatter), each grain tested
// against the grains of the cells its box can reach.
//
// A single grid must have cells as wide as the widest box, so at a wide size
// ratio (lognormal COV 80 %: largest/smallest diameter ~ 50) each cell holds
// dozens of small grains and the tests grow with the square of that. Here the
// grid is hierarchical (Ogarko & Luding 2012): level L has cells of width
// w_max / 2^L, a grain lives on the level with the narrowest cells still as
// wide as its box, and each grain searches its own level and every coarser
// one. With a size ratio below 2 there is one level: the plain cell list.
// Stateless between calls; serial, like the Bullet strategies it is compared to.
class CellListBroadphase final : public Broadphase {
 public:
  std::string_view name() const override { return "grid"; }
  void find_pairs(const GrainBounds& grains, std::vector<CandidatePair>& out) override;
  std::size_t memory_bytes() const override;

  // Levels used by the last call (1 for a size ratio below 2).
  std::size_t levels() const { return levels_used_; }

 private:
  struct Level {
    double cell = 0;      // cell edge (length)
    double max_half = 0;  // widest half box width of this level's grains
    Vec3 origin = Vec3::Zero();
    std::array<std::int64_t, 3> dims{};
    std::vector<std::uint32_t> cell_start;  // CSR over cells, size cells + 1
    std::vector<std::uint32_t> members;     // slots, grouped by cell
  };
  void bin(Level& level, const GrainBounds& g, const std::vector<std::uint32_t>& slots);

  std::vector<Level> levels_;
  std::size_t levels_used_ = 0;
  std::vector<std::uint8_t> level_of_;
  std::vector<std::vector<std::uint32_t>> slots_of_level_;
  std::vector<std::uint32_t> cell_of_;  // scratch: each member's cell in its level
};

}  // namespace hf
