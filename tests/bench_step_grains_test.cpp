// Contract of `hopperflow bench step --grains N`: it steps N generated grains
// and reports them with a positive peak resident memory and the bytes per
// grain-step of the traffic model; bad input ends it with exit 2 naming the
// option. The traffic model's per-grain and per-pair bytes are pinned to the
// engine's element sizes. Timings are never asserted.
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "bench/step_traffic.hpp"
#include "command_output.hpp"

namespace hf::bench {
namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string item; std::getline(ss, item, ',');) out.push_back(item);
  return out;
}

TEST(StepBenchGrains, ReportsTheGeneratedGrainsAndAPositivePeakRss) {
  const CommandOutput r = command_output(hopperflow_command({"bench", "step", "--grains", "3000", "--steps", "3",
                                                             "--warmup", "1", "--repeats", "1", "--threads", "1",
                                                             "--format", "csv"}));
  ASSERT_EQ(r.code, 0) << r.out;
  std::istringstream in(r.out);
  std::string header_line, row_line;
  std::getline(in, header_line);
  std::getline(in, row_line);
  const auto header = split(header_line), row = split(row_line);
  ASSERT_EQ(header.size(), row.size()) << r.out;
  auto field = [&](const std::string& name) {
    for (std::size_t k = 0; k < header.size(); ++k)
      if (header[k] == name) return row[k];
    ADD_FAILURE() << "no column " << name << " in " << header_line;
    return std::string("0");
  };
  EXPECT_EQ(field("threads"), "1");
  EXPECT_EQ(field("grains"), "3000");
  EXPECT_EQ(field("steps"), "3");
  EXPECT_GT(std::stod(field("peak_rss_bytes")), 0.0);
  EXPECT_GT(std::stod(field("peak_rss_bytes_per_grain")), 0.0);
  EXPECT_GT(std::stod(field("pairs")), 0.0);
  // At least the grains' own arrays (no pair touching): see GrainOnlyStep below.
  EXPECT_GE(std::stod(field("bytes_per_grain_step")), 710.0);
}

TEST(StepBenchGrains, HelpNamesTheGeneratorOptions) {
  const CommandOutput r = command_output(hopperflow_command({"bench", "step", "--help"}));
  EXPECT_EQ(r.code, 0) << r.out;
  for (const char* option : {"--grains", "--cov", "--seed", "--packing", "--steps", "--threads"})
    EXPECT_NE(r.out.find(option), std::string::npos) << option;
}

TEST(StepBenchGrains, BadInputExitsTwoNamingTheOption) {
  auto rejected = [](std::vector<std::string> args, const std::string& must_name) {
    args.insert(args.begin(), {"bench", "step"});
    const CommandOutput r = command_output(hopperflow_command(args));
    EXPECT_EQ(r.code, 2) << r.out;
    EXPECT_NE(r.out.find(must_name), std::string::npos) << "expected '" << must_name << "' in\n" << r.out;
  };
  rejected({"--grains", "1"}, "--grains = 1: accepted 0 (the --packing) or [2, 10000000]");
  rejected({"--grains", "20000000"}, "--grains = 20000000: accepted 0 (the --packing) or [2, 10000000]");
  rejected({"--grains", "100", "--cov", "3"}, "--cov = 3: accepted [0, 2]");
}

// A grain's own arrays, per step: kick-drift reads and writes v, w, x (6 x 24),
// reads F, T (2 x 24), 1/m, 1/I (2 x 8) and the rebuild reference (24), writes
// the pair loop's copy of x (24): 256. Forces: m (8), v, w (48), position and
// radius (32), the 64-byte sums written then added to (128): 216. Gather-kick:
// sums (64), the crossing offset (4), r, 1/m, 1/I (24), F, T written (48),
// coordination (2), v, w read and written (96): 238. One more offset closes the list.
TEST(StepTraffic, GrainOnlyStepMoves710BytesPerGrain) {
  StepCounts c;
  c.grains = 1000;
  EXPECT_EQ(total_bytes(step_traffic(c)), 710.0 * 1000 + 4);
}

// A pair apart: its (i, j) (8) and spring_live read and written (2). A touching
// pair inside a block adds the touching list written and read (8), c_n (8), the
// spring read and written (48) and its crossing slot index (4).
TEST(StepTraffic, PairsApartMoveTenBytesAndTouchingPairsSeventyEight) {
  StepCounts c;
  c.grains = 10;
  c.pairs = 4;
  c.touching = 2;
  EXPECT_EQ(total_bytes(step_traffic(c)), 710.0 * 10 + 4 + 4 * 10 + 2 * 68);
}

}  // namespace
}  // namespace hf::bench
