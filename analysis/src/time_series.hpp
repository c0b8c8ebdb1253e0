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

// A(l) = sum_t q~(t) q~(t + l) / (number of pairs with both samples present), l = 0..max_lag, with q~
// normalised over the whole signal: A(0) = 1, a periodic signal of period T peaks again at l = T/dt.
std::vector<double> autocorrelation(SignalView s, std::size_t max_lag);

struct Peak {
  double lag;    // in samples, refined by a parabola through the three samples around the maximum
  double value;  // the parabola's maximum
};
// The dominant non-zero-lag peak: among the local maxima after the first local minimum of A (the
// decay of the zero-lag peak), the first one at least 0.8 times as high as the highest (so that
// multiples of the period, as high as the period's own peak, are not taken). NaN lag when none.
Peak dominant_peak(const std::vector<double>& a);

// Linear interpolation of A at a fractional lag (NaN outside).
double value_at(const std::vector<double>& a, double lag);

// Linear fit y = a + b x over the finite pairs; r2 = coefficient of determination.
struct LinearFit {
  double intercept, slope, r2;
  std::size_t count;
};
LinearFit linear_fit(const std::vector<double>& x, const std::vector<double>& y);

// Wraps x into [-period/2, period/2).
double wrap_centered(double x, double period);

}  // namespace hf::analysis
