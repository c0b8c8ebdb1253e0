#pragma once
#include <cstddef>
#include <vector>

#include "time_series.hpp"

namespace hf::analysis {

// Whether an autocorrelation A(l) (time_series.hpp, the same pairs at every lag) shows a period, and
// which: the study's "main period T is the lag of the dominant non-zero peak", with no time scale
// assumed beyond the searched lags. docs/ANALYSIS.md "Period detection" states the rules and why.

enum class PeriodStatus {
  periodic,         // the dominant peak reaches the threshold and stands above the noise band
  none,             // no peak out of the noise after the zero-lag decay (white noise; a drift, A
                    // never reaching zero, has no peak at all)
  edge,             // the dominant peak is A still rising at the longest lag: the period lies beyond
  below_threshold,  // a peak that stands out of the noise but stays below the threshold
  not_significant,  // a peak at or above the threshold but inside the noise band at its lag
};
const char* status_name(PeriodStatus status);

// q: the last lag before A first drops to or below zero (the decay of the zero-lag peak); the
// longest lag when A never does.
std::size_t zero_lag_decay(const std::vector<double>& a);

// Bartlett's 95 % band of the estimator under the null of a process with no memory beyond its
// decorrelation time q: band(l) = z sqrt((1 + 2 sum_{i=1}^{min(l-1, q)} A(i)^2) / P'_l), z = 1.96,
// P'_l the pairs at lag l. NaN at lag 0, where nothing is tested.
constexpr double kBandZ = 1.96;
std::vector<double> bartlett_band(const Autocorrelation& a);

// The factor (instead of 1.96) that the searched lags' noise exceeds somewhere with 5 % probability:
// z with Phi(z)^N = 0.95, N = max(1, (L - q) / (q + 1)) roughly independent lags after the decay,
// at least 1.96. A peak below the threshold must stand above band * z / 1.96 to count as a peak at
// all: the 95 % band alone is crossed by about 2.5 % of the lags of white noise, i.e. somewhere in
// nearly every search over hundreds of lags.
double search_band_factor(std::size_t longest_lag, std::size_t decay);

struct PeriodSearch {
  PeriodStatus status = PeriodStatus::none;
  // The dominant peak's lag in samples, A there (linear interpolation) and the band there; for none
  // the highest local maximum after the decay (NaN when there is none); NaN for edge.
  double lag;
  double value;
  double band;
};

// The peaks are the local maxima after the zero-lag decay, each refined by a least-squares parabola
// over the lags within q/2 of it, re-centred on its vertex until it stays (a maximum whose parabola
// is not concave, or whose vertex runs off, is a wiggle on a slope); one whose vertex lies at or
// beyond the longest lag is the edge. A peak counts when it reaches `threshold` or stands above the
// search band; the dominant one is the first that reaches 0.8 of the highest (a period's multiples
// 2T, 3T peak about as high, a strong second harmonic's T/2 lower).
PeriodSearch find_period(const Autocorrelation& a, const std::vector<double>& band, double threshold);

}  // namespace hf::analysis

namespace hf::analysis {

// The contiguous run of heights [lo, hi] around the probe where the probe's period T holds: A(T, z)
// >= threshold and A(T, z) > band(T, z). found = false (lo = hi = probe) when the probe itself fails.
struct HeightRun {
  std::size_t lo, hi;
  bool found;
};
HeightRun periodic_run(const std::vector<double>& a_at_period, const std::vector<double>& band_at_period,
                       std::size_t probe, double threshold);

}  // namespace hf::analysis
