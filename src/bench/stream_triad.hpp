#pragma once
#include <cstddef>
#include <memory>

namespace hf::bench {

// STREAM's accounting: a triad element reads b and c and writes a, 3 doubles
// = 24 bytes. The write-allocate read of a's line, which the hardware does
// too unless it streams the store, is not counted (STREAM does not count it).
inline constexpr std::size_t kTriadBytesPerElement = 3 * sizeof(double);

// The three arrays of one triad measurement, left uninitialised on allocation
// so that first_touch() decides on which thread (and NUMA node) each page lands.
struct TriadArrays {
  explicit TriadArrays(std::size_t elements);
  std::size_t n;
  std::unique_ptr<double[]> a, b, c;
};

// The values first_touch() gives element i: small integers and halves, so
// that b + s c is exact in double for small integer s and a test can check
// every element.
inline double triad_b(std::size_t i) { return static_cast<double>(i % 1000); }
inline double triad_c(std::size_t i) { return 0.5 * static_cast<double>(i % 7); }

// Writes a = 0, b = triad_b(i), c = triad_c(i) with the same static OpenMP
// schedule as triad(), so each thread's pages are the ones it streams later.
void first_touch(TriadArrays& arrays);

// a[i] = b[i] + s * c[i] over all elements, OpenMP static schedule, at the
// current omp_get_max_threads().
void triad(TriadArrays& arrays, double s);

// The index of the first element where a != b + s c, or n when all are right.
std::size_t first_wrong_triad_element(const TriadArrays& arrays, double s);

}  // namespace hf::bench
