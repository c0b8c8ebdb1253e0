#include "period_detection.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hf::analysis {
namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// A period's multiples peak about as high as the period itself; a strong second harmonic's T/2
// peak is lower ((b^2 - 1) / (b^2 + 1) of T's for a second harmonic b times the fundamental).
constexpr double kDominantFraction = 0.8;
constexpr int kMaxRecentring = 16;

// Least-squares parabola A(m + h u) = c0 + c1 u + c2 u^2 over the finite lags of [lo, hi]; u = (l - m)/h
// keeps the normal equations of order one however wide the window.
struct Parabola {
  double c0 = 0, c1 = 0, c2 = 0;
  bool ok = false;
};

Parabola fit_parabola(const std::vector<double>& a, std::size_t lo, std::size_t hi, double m, double h) {
  double s[5] = {}, r[3] = {};
  int n = 0;
  for (std::size_t l = lo; l <= hi; ++l) {
    if (!std::isfinite(a[l])) continue;
    const double u = (static_cast<double>(l) - m) / h;
    double p = 1;
    for (int k = 0; k < 5; ++k) {
      if (k < 3) r[k] += a[l] * p;
      s[k] += p;
      p *= u;
    }
    ++n;
  }
  Parabola f;
  if (n < 3) return f;
  // Cramer's rule on [s0 s1 s2; s1 s2 s3; s2 s3 s4] (c0 c1 c2) = (r0 r1 r2).
  auto det3 = [](double a11, double a12, double a13, double a21, double a22, double a23, double a31, double a32,
                 double a33) { return a11 * (a22 * a33 - a23 * a32) - a12 * (a21 * a33 - a23 * a31) + a13 * (a21 * a32 - a22 * a31); };
  const double d = det3(s[0], s[1], s[2], s[1], s[2], s[3], s[2], s[3], s[4]);
  if (!(std::abs(d) > 1e-12 * s[0] * s[2] * s[4])) return f;
  f.c0 = det3(r[0], s[1], s[2], r[1], s[2], s[3], r[2], s[3], s[4]) / d;
  f.c1 = det3(s[0], r[0], s[2], s[1], r[1], s[3], s[2], r[2], s[4]) / d;
  f.c2 = det3(s[0], s[1], r[0], s[1], s[2], r[1], s[2], s[3], r[2]) / d;
  f.ok = true;
  return f;
}

enum class Kind { rejected, peak, edge };
struct Refined {
  Kind kind = Kind::rejected;
  double lag = kNaN;
};

// From a local maximum at `start`, fits the parabola over the lags within `half` of the window's
// centre and moves the window to the vertex (at most `half` per step: far outside its window the
// parabola says only which way) until the vertex lies within a sample of the centre. On a flat,
// noisy top the lag is then set by the whole peak, not by whichever wiggle is highest.
Refined refine(const std::vector<double>& a, std::size_t start, std::size_t half, std::size_t decay) {
  const std::size_t L = a.size() - 1;
  const double h = static_cast<double>(half);
  double c = static_cast<double>(start);
  for (int step = 0; step < kMaxRecentring; ++step) {
    const auto m = static_cast<std::size_t>(std::lround(c));
    const std::size_t lo = m > half ? m - half : 0, hi = std::min(L, m + half);
    const double md = static_cast<double>(m);
    const Parabola p = fit_parabola(a, lo, hi, md, h);
    if (!p.ok) return {};
    const bool rising_at_end = hi == L && p.c1 + 2 * p.c2 * (static_cast<double>(hi) - md) / h > 0;
    if (!(p.c2 < 0)) return {rising_at_end ? Kind::edge : Kind::rejected, kNaN};
    const double vertex = md - h * p.c1 / (2 * p.c2);
    if (vertex >= static_cast<double>(L) && hi == L) return {Kind::edge, kNaN};
    if (std::abs(vertex - md) <= 1) return vertex > static_cast<double>(decay) ? Refined{Kind::peak, vertex} : Refined{};
    c = std::clamp(std::clamp(vertex, c - h, c + h), 0.0, static_cast<double>(L));
  }
  return {};
}

// Standard normal upper quantile: z with P(Z > z) = tail, by bisection (erfc is monotone).
double normal_upper_quantile(double tail) {
  double lo = 0, hi = 40;
  for (int i = 0; i < 200 && hi - lo > 1e-12; ++i) {
    const double mid = 0.5 * (lo + hi);
    (0.5 * std::erfc(mid / std::sqrt(2.0)) > tail ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

struct Candidate {
  double lag, value, band;
  bool edge;
};
}  // namespace

const char* status_name(PeriodStatus status) {
  switch (status) {
    case PeriodStatus::periodic: return "periodic";
    case PeriodStatus::none: return "none";
    case PeriodStatus::edge: return "edge";
    case PeriodStatus::below_threshold: return "below_threshold";
    case PeriodStatus::not_significant: return "not_significant";
  }
  return "none";
}

std::size_t zero_lag_decay(const std::vector<double>& a) {
  for (std::size_t l = 1; l < a.size(); ++l)
    if (a[l] <= 0) return l - 1;
  return a.empty() ? 0 : a.size() - 1;
}

std::vector<double> bartlett_band(const Autocorrelation& a) {
  const std::size_t L = a.longest_lag(), q = zero_lag_decay(a.value);
  std::vector<double> band(a.value.size(), kNaN);
  double sum = 0;  // sum_{i=1}^{min(l-1, q)} A(i)^2
  for (std::size_t l = 1; l <= L; ++l) {
    const std::size_t i = l - 1;
    if (i >= 1 && i <= q && std::isfinite(a.value[i])) sum += a.value[i] * a.value[i];
    if (a.pairs[l] > 0) band[l] = kBandZ * std::sqrt((1 + 2 * sum) / static_cast<double>(a.pairs[l]));
  }
  return band;
}

double search_band_factor(std::size_t longest_lag, std::size_t decay) {
  const double lags = longest_lag > decay ? static_cast<double>(longest_lag - decay) : 0.0;
  const double n = std::max(1.0, lags / static_cast<double>(decay + 1));
  const double tail = -std::expm1(std::log(0.95) / n);  // 1 - 0.95^(1/n), accurate for large n
  return std::max(kBandZ, normal_upper_quantile(tail));
}

PeriodSearch find_period(const Autocorrelation& ac, const std::vector<double>& band, double threshold) {
  const std::vector<double>& a = ac.value;
  const std::size_t L = ac.longest_lag(), q = zero_lag_decay(a);
  PeriodSearch none{PeriodStatus::none, kNaN, kNaN, kNaN};
  if (q + 2 > L) return none;  // A never drops to zero, or drops at the last lags: no room for a peak
  const std::size_t half = std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(0.5 * static_cast<double>(q))));
  const double search = search_band_factor(L, q) / kBandZ;

  std::vector<Candidate> peaks;
  Candidate highest_rejected{kNaN, -std::numeric_limits<double>::infinity(), kNaN, false};
  std::size_t next = q + 1;
  for (std::size_t l = q + 1; l <= L; ++l) {
    if (l < next || !std::isfinite(a[l]) || !std::isfinite(a[l - 1]) || !(a[l] > a[l - 1])) continue;
    if (l < L && !(a[l] >= a[l + 1])) continue;  // a local maximum, or A rising at the last lag
    // Starts closer than half/2 follow the same path; spacing them bounds the work on noisy slopes.
    next = l + std::max<std::size_t>(1, half / 2);
    const Refined r = refine(a, l, half, q);
    if (r.kind == Kind::rejected) continue;
    const bool edge = r.kind == Kind::edge;
    const double lag = edge ? static_cast<double>(L) : r.lag;
    const double value = edge ? a[L] : value_at(a, lag), b = value_at(band, lag);
    if (value >= threshold || value > search * b)
      peaks.push_back({lag, value, b, edge});
    else if (!edge && value > highest_rejected.value)
      highest_rejected = {lag, value, b, false};
    if (edge) break;
    next = std::max(next, static_cast<std::size_t>(std::ceil(lag)) + half);
  }
  // No peak out of the noise: still say where the highest one is (the study plots the maximum
  // autocorrelation of every run, periodic or not).
  if (peaks.empty())
    return std::isfinite(highest_rejected.lag)
               ? PeriodSearch{PeriodStatus::none, highest_rejected.lag, highest_rejected.value, highest_rejected.band}
               : none;
  // Starts on either side of one peak converge to it: keep it once.
  std::sort(peaks.begin(), peaks.end(), [](const Candidate& x, const Candidate& y) { return x.lag < y.lag; });
  peaks.erase(std::unique(peaks.begin(), peaks.end(), [](const Candidate& x, const Candidate& y) { return y.lag - x.lag < 1; }),
              peaks.end());
  double highest = -std::numeric_limits<double>::infinity();
  for (const Candidate& p : peaks) highest = std::max(highest, p.value);
  const double floor = highest - (1 - kDominantFraction) * std::abs(highest);
  const Candidate& d = *std::find_if(peaks.begin(), peaks.end(), [&](const Candidate& p) { return p.value >= floor; });
  if (d.edge) return {PeriodStatus::edge, kNaN, kNaN, kNaN};
  const PeriodStatus status = d.value < threshold   ? PeriodStatus::below_threshold
                              : !(d.value > d.band) ? PeriodStatus::not_significant
                                                    : PeriodStatus::periodic;
  return {status, d.lag, d.value, d.band};
}

}  // namespace hf::analysis

namespace hf::analysis {

HeightRun periodic_run(const std::vector<double>& a_at_period, const std::vector<double>& band_at_period,
                       std::size_t probe, double threshold) {
  auto holds = [&](std::size_t k) { return a_at_period[k] >= threshold && a_at_period[k] > band_at_period[k]; };
  HeightRun run{probe, probe, probe < a_at_period.size() && holds(probe)};
  if (!run.found) return run;
  while (run.lo > 0 && holds(run.lo - 1)) --run.lo;
  while (run.hi + 1 < a_at_period.size() && holds(run.hi + 1)) ++run.hi;
  return run;
}

}  // namespace hf::analysis
