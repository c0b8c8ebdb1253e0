#include "bench/stream_triad.hpp"

namespace hf::bench {

TriadArrays::TriadArrays(std::size_t elements)
    : n(elements), a(new double[elements]), b(new double[elements]), c(new double[elements]) {}

void first_touch(TriadArrays& t) {
  double* a = t.a.get();
  double* b = t.b.get();
  double* c = t.c.get();
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(t.n);
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    a[i] = 0.0;
    b[i] = triad_b(static_cast<std::size_t>(i));
    c[i] = triad_c(static_cast<std::size_t>(i));
  }
}

void triad(TriadArrays& t, double s) {
  double* __restrict a = t.a.get();
  const double* __restrict b = t.b.get();
  const double* __restrict c = t.c.get();
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(t.n);
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < n; ++i) a[i] = b[i] + s * c[i];
}

std::size_t first_wrong_triad_element(const TriadArrays& t, double s) {
  for (std::size_t i = 0; i < t.n; ++i)
    if (t.a[i] != triad_b(i) + s * triad_c(i)) return i;
  return t.n;
}

}  // namespace hf::bench
