// `hopperflow bench stream`: the memory bandwidth this machine sustains on
// STREAM's triad, the bound the step's bytes per grain-step are held against.
#include <omp.h>

#include <algorithm>
#include <boost/program_options.hpp>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "bench/bench_options.hpp"
#include "bench/benchmarks.hpp"
#include "bench/stream_triad.hpp"

namespace po = boost::program_options;

namespace hf::bench {

namespace {

constexpr double kScalar = 3.0;  // STREAM's
constexpr std::size_t kMaxArrayMiB = 4096;
constexpr int kMaxRepeats = 1000;

}  // namespace

int stream_main(int argc, char** argv) {
  std::size_t array_mib = 0;
  int repeats = 0;
  std::string threads_text, format;
  po::options_description opts(
      "hopperflow bench stream: memory bandwidth of STREAM's triad a[i] = b[i] + 3 c[i] on three double arrays\n"
      "far larger than the last-level cache, first touched in parallel by the threads that stream them.\n"
      "Bytes are counted as STREAM counts them: 24 per element per triad (read b and c, write a); the\n"
      "write-allocate read of a is not counted. GB/s = 1e9 bytes/s. 'best' is STREAM's quoted rate (the\n"
      "fastest repeat); 'median' is the typical one on a shared machine. Options");
  opts.add_options()("help,h", "show this help")(
      "array-mib", po::value(&array_mib)->default_value(256),
      "size of each of the three arrays in MiB (2^20 bytes), in [1, 4096]; keep 3 x this far above the "
      "last-level cache")("repeats", po::value(&repeats)->default_value(10),
                          "timed triads per thread count, in [1, 1000], after one untimed")(
      "threads", po::value(&threads_text)->default_value("1,2"), "comma-separated OpenMP thread counts, each in [1, 256]")(
      "format", po::value(&format)->default_value("table"), "table | csv");
  po::variables_map vm;
  std::vector<int> threads;
  try {
    po::store(po::parse_command_line(argc, argv, opts), vm);
    if (vm.count("help")) {
      std::cout << opts;
      return 0;
    }
    po::notify(vm);
    if (array_mib < 1 || array_mib > kMaxArrayMiB)
      throw std::invalid_argument("--array-mib = " + std::to_string(array_mib) + ": accepted [1, " +
                                  std::to_string(kMaxArrayMiB) + "]");
    if (repeats < 1 || repeats > kMaxRepeats)
      throw std::invalid_argument("--repeats = " + std::to_string(repeats) + ": accepted [1, " +
                                  std::to_string(kMaxRepeats) + "]");
    if (format != "table" && format != "csv")
      throw std::invalid_argument("--format = '" + format + "': accepted table | csv");
    threads = parse_thread_counts(threads_text);
  } catch (const std::exception& e) {
    std::cerr << "hopperflow bench stream: " << e.what() << "\n";
    return 2;
  }

  try {
    const std::size_t n = array_mib * (std::size_t{1} << 20) / sizeof(double);
    const double bytes = static_cast<double>(kTriadBytesPerElement * n);
    if (format == "csv")
      std::printf("threads,elements,array_mib,repeats,best_gb_s,median_gb_s,worst_gb_s\n");
    else
      std::printf("triad on 3 x %zu MiB (%zu doubles each), %d timed repeats, %.0f bytes counted per triad\n"
                  "%8s %14s %14s %14s\n",
                  array_mib, n, repeats, bytes, "threads", "best GB/s", "median GB/s", "worst GB/s");
    for (int t : threads) {
      omp_set_num_threads(t);
      // Fresh arrays per thread count: each count's own threads place its pages.
      TriadArrays arrays(n);
      first_touch(arrays);
      triad(arrays, kScalar);  // untimed: faults, frequency ramp
      std::vector<double> rate;
      for (int r = 0; r < repeats; ++r) {
        const auto t0 = std::chrono::steady_clock::now();
        triad(arrays, kScalar);
        const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        rate.push_back(bytes / s / 1e9);
      }
      // A wrong result would make the rate meaningless (and catches a loop the compiler dropped).
      const std::size_t bad = first_wrong_triad_element(arrays, kScalar);
      if (bad != n) throw std::runtime_error("triad result wrong at element " + std::to_string(bad));
      const double best = *std::max_element(rate.begin(), rate.end());
      const double worst = *std::min_element(rate.begin(), rate.end());
      if (format == "csv")
        std::printf("%d,%zu,%zu,%d,%.4g,%.4g,%.4g\n", t, n, array_mib, repeats, best, median(rate), worst);
      else
        std::printf("%8d %14.2f %14.2f %14.2f\n", t, best, median(rate), worst);
      std::fflush(stdout);
    }
  } catch (const std::exception& e) {
    std::cerr << "hopperflow bench stream: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

}  // namespace hf::bench
