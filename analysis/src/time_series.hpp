#pragma once
#include <cstddef>
#include <vector>

namespace hf::analysis {

// Signals sampled at a constant interval dt; NaN marks a missing sample and is skipped.
struct MeanStd {
  double mean, std;  // population standard deviation (divides by the count)
  std::size_t count;
};

// Strided view: sample k of the signal is data[offset + k * stride] (a column of a [time][space] map).
struct SignalView {
  const double* data;
  std::size_t n, stride;
  double operator[](std::size_t k) const { return data[k * stride]; }
};

MeanStd mean_std(SignalView s);
// (q - mean) / std, NaN where q is missing or the signal has no variance (std <= 1e-10 |mean|).
std::vector<double> normalised(SignalView s);

// The autocorrelation as the study defines it, "the correlation of Q(t, z) with Q(t + dt, z)", with
// the same number of pairs at every lag: with L the longest lag and P = n - L, A(l) is the Pearson
// correlation of the segments q(0 .. P-1) and q(l .. l+P-1), l = 0..L, over the pairs where both
// samples are present (P'_l of them). Every lag correlates the same number of samples, so its noise
// does not grow with l as that of sum / (n - l) does; each segment is centred and scaled by itself,
// so A(0) = 1 and |A| <= 1 even where the amplitude drifts over the window (a product normalised by
// the whole window's variance exceeded 1 on the reference run's first half-window: 0.998 against a
// Pearson 0.974 for speed at z = 40).
struct Autocorrelation {
  std::vector<double> value;       // A(l), l = 0..L; NaN where no pair is present
  std::vector<std::size_t> pairs;  // P'_l
  std::size_t longest_lag() const { return value.empty() ? 0 : value.size() - 1; }
};
// Throws std::invalid_argument unless 1 <= longest_lag < s.n.
Autocorrelation autocorrelation(SignalView s, std::size_t longest_lag);

// Linear interpolation of A at a fractional lag (NaN outside).
double value_at(const std::vector<double>& a, double lag);

// Linear fit y = a + b x over the finite pairs; r2 = coefficient of determination.
struct LinearFit {
  double intercept, slope, r2;
  std::size_t count;
};
LinearFit linear_fit(const std::vector<double>& x, const std::vector<double>& y);

// Wraps x into [-period/2, period/2) (arrival-time differences; see wrap_lag_fraction for the lag).
double wrap_centered(double x, double period);

}  // namespace hf::analysis
