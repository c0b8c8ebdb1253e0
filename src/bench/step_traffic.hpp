#pragma once
#include <cstddef>
#include <string>
#include <vector>

namespace hf::bench {

// What one step between pair-list rebuilds is made of, as counted by the
// Simulation (SimulationStats) at the end of a timed run.
struct StepCounts {
  std::size_t grains = 0;
  std::size_t pairs = 0;            // pairs in the list (within the skin)
  std::size_t touching = 0;         // of those, touching at the last force evaluation
  std::size_t crossing_pairs = 0;   // pairs whose j lies in a later block: one crossing slot each
  std::size_t wall_candidates = 0;  // grain-wall candidates, all walls
  std::size_t wall_touching = 0;
};

// One array's share of a step's memory traffic.
struct TrafficTerm {
  std::string pass;   // kick-drift | forces | gather-kick
  std::string array;  // the array, as named in the engine
  double bytes = 0;   // per step, all grains
};

// The bytes one step (Simulation::step without a rebuild) moves between the
// cores and memory, array by array, from the sizes of the engine's own
// element types and these counts. Counted the way STREAM counts: the bytes of
// every field a pass reads, plus those of every field it writes (a field read
// and written counts twice), once per pass, however often the pass revisits
// it while it is in cache. A touching pair whose j is in another block reads
// j's position, velocity and spin from that block too; which crossing pairs
// touch is not counted by the engine, so their number is estimated as
// crossing_pairs * touching / pairs. Write-allocate reads and the pair-list
// rebuilds (their share is timed separately) are not counted, so this is a
// lower bound of what the step makes the memory move.
std::vector<TrafficTerm> step_traffic(const StepCounts& counts);

double total_bytes(const std::vector<TrafficTerm>& terms);

}  // namespace hf::bench
