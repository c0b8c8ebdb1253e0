// Contract of `hopperflow bench stream`: the triad computes a = b + s c on
// every element at any thread count, the help names every option, and bad
// input ends the command with exit 2 and a message naming the option, the
// value and the accepted range. Timings are never asserted.
#include <gtest/gtest.h>
#include <omp.h>

#include <sstream>
#include <string>

#include "bench/stream_triad.hpp"
#include "command_output.hpp"

namespace hf::bench {
namespace {

TEST(StreamTriad, EveryElementIsBPlusScalarTimesCAtOneAndTwoThreads) {
  for (int threads : {1, 2}) {
    omp_set_num_threads(threads);
    TriadArrays t(100'003);  // odd: the last thread's share is ragged
    first_touch(t);
    EXPECT_EQ(t.a[5], 0.0);
    EXPECT_EQ(t.b[1234], 234.0);
    EXPECT_EQ(t.c[13], 3.0);  // 0.5 * (13 % 7)
    triad(t, 3.0);
    EXPECT_EQ(first_wrong_triad_element(t, 3.0), t.n);
    EXPECT_EQ(t.a[1234], 237.0);  // b = 234, c = 0.5 * (1234 % 7 = 2) = 1
    EXPECT_EQ(t.a[t.n - 1], triad_b(t.n - 1) + 3.0 * triad_c(t.n - 1));
    t.a[777] += 1.0;
    EXPECT_EQ(first_wrong_triad_element(t, 3.0), 777u);
  }
}

TEST(StreamTriad, CountsTwentyFourBytesPerElementAsStreamDoes) { EXPECT_EQ(kTriadBytesPerElement, 24u); }

TEST(StreamBenchCommand, HelpExitsZeroAndNamesEveryOption) {
  const CommandOutput r = command_output(hopperflow_command({"bench", "stream", "--help"}));
  EXPECT_EQ(r.code, 0) << r.out;
  for (const char* option : {"--help", "--array-mib", "--repeats", "--threads", "--format"})
    EXPECT_NE(r.out.find(option), std::string::npos) << option << " missing from\n" << r.out;
  EXPECT_NE(r.out.find("24 per element"), std::string::npos) << r.out;
}

TEST(StreamBenchCommand, SmallRunPrintsOneCsvRowPerThreadCount) {
  const CommandOutput r = command_output(
      hopperflow_command({"bench", "stream", "--array-mib", "1", "--repeats", "2", "--threads", "1,2", "--format", "csv"}));
  ASSERT_EQ(r.code, 0) << r.out;
  std::istringstream in(r.out);
  std::string header, row1, row2;
  std::getline(in, header);
  std::getline(in, row1);
  std::getline(in, row2);
  EXPECT_EQ(header, "threads,elements,array_mib,repeats,best_gb_s,median_gb_s,worst_gb_s");
  EXPECT_EQ(row1.rfind("1,131072,1,2,", 0), 0u) << row1;
  EXPECT_EQ(row2.rfind("2,131072,1,2,", 0), 0u) << row2;
}

void expect_rejected(const std::vector<std::string>& args, const std::string& must_name) {
  std::vector<std::string> all{"bench", "stream"};
  all.insert(all.end(), args.begin(), args.end());
  const CommandOutput r = command_output(hopperflow_command(all));
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find(must_name), std::string::npos) << "expected '" << must_name << "' in\n" << r.out;
}

TEST(StreamBenchCommand, BadInputExitsTwoNamingOptionValueAndRange) {
  expect_rejected({"--array-mib", "0"}, "--array-mib = 0: accepted [1, 4096]");
  expect_rejected({"--array-mib", "5000"}, "--array-mib = 5000: accepted [1, 4096]");
  expect_rejected({"--repeats", "0"}, "--repeats = 0: accepted [1, 1000]");
  expect_rejected({"--threads", "1,x"}, "--threads = '1,x': 'x' is not a count in [1, 256]");
  expect_rejected({"--threads", "0"}, "--threads = '0': '0' is not a count in [1, 256]");
  expect_rejected({"--format", "json"}, "--format = 'json': accepted table | csv");
  expect_rejected({"--array-mib", "lots"}, "array-mib");
  expect_rejected({"--no-such-option"}, "no-such-option");
}

}  // namespace
}  // namespace hf::bench
