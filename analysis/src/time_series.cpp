#include "time_series.hpp"

#include <cmath>
#include <limits>

namespace hf::analysis {
namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}

MeanStd mean_std(SignalView s) {
  double sum = 0;
  std::size_t n = 0;
  for (std::size_t k = 0; k < s.n; ++k)
    if (std::isfinite(s[k])) {
      sum += s[k];
      ++n;
    }
  if (n == 0) return {kNaN, kNaN, 0};
  const double mean = sum / n;
  double var = 0;
  for (std::size_t k = 0; k < s.n; ++k)
    if (std::isfinite(s[k])) var += (s[k] - mean) * (s[k] - mean);
  return {mean, std::sqrt(var / n), n};
}

std::vector<double> normalised(SignalView s) {
  const MeanStd m = mean_std(s);
  std::vector<double> out(s.n, kNaN);
  // A constant signal carries only round-off (std ~ 1e-16 |mean|): normalising it would blow that
  // noise up to unit variance, so it counts as having no variance.
  if (!(m.std > 1e-10 * std::abs(m.mean))) return out;
  for (std::size_t k = 0; k < s.n; ++k)
    if (std::isfinite(s[k])) out[k] = (s[k] - m.mean) / m.std;
  return out;
}

std::vector<double> autocorrelation(SignalView s, std::size_t max_lag) {
  const std::vector<double> q = normalised(s);
  std::vector<double> a(max_lag + 1, kNaN);
  const std::size_t n = q.size();
  for (std::size_t l = 0; l <= max_lag && l < n; ++l) {
    double sum = 0;
    std::size_t pairs = 0;
    for (std::size_t t = 0; t + l < n; ++t) {
      const double p = q[t] * q[t + l];
      if (std::isfinite(p)) {
        sum += p;
        ++pairs;
      }
    }
    if (pairs > 0) a[l] = sum / pairs;
  }
  return a;
}

Peak dominant_peak(const std::vector<double>& a) {
  const std::size_t n = a.size();
  std::size_t l = 1;
  while (l + 1 < n && std::isfinite(a[l]) && std::isfinite(a[l + 1]) && a[l + 1] <= a[l]) ++l;  // zero-lag decay
  std::vector<Peak> peaks;
  double highest = -std::numeric_limits<double>::infinity();
  for (; l + 1 < n; ++l) {
    if (!(std::isfinite(a[l - 1]) && std::isfinite(a[l]) && std::isfinite(a[l + 1]))) continue;
    if (!(a[l] > a[l - 1] && a[l] >= a[l + 1])) continue;
    const double denom = a[l - 1] - 2 * a[l] + a[l + 1];
    const double shift = denom < 0 ? 0.5 * (a[l - 1] - a[l + 1]) / denom : 0.0;
    const double value = a[l] - 0.25 * (a[l - 1] - a[l + 1]) * shift;
    peaks.push_back({static_cast<double>(l) + shift, value});
    highest = std::max(highest, value);
  }
  // A periodic signal peaks again at every multiple of its period, all about as high: the period is
  // the first peak that reaches kPeakFraction of the highest one.
  constexpr double kPeakFraction = 0.8;
  for (const Peak& p : peaks)
    if (p.value >= kPeakFraction * highest) return p;
  return {kNaN, kNaN};
}

double value_at(const std::vector<double>& a, double lag) {
  if (!(lag >= 0) || a.empty() || lag > static_cast<double>(a.size() - 1)) return kNaN;
  const auto i = static_cast<std::size_t>(lag);
  if (i + 1 >= a.size()) return a.back();
  const double f = lag - i;
  return a[i] + f * (a[i + 1] - a[i]);
}

LinearFit linear_fit(const std::vector<double>& x, const std::vector<double>& y) {
  double sx = 0, sy = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < x.size() && i < y.size(); ++i)
    if (std::isfinite(x[i]) && std::isfinite(y[i])) {
      sx += x[i];
      sy += y[i];
      ++n;
    }
  if (n < 2) return {kNaN, kNaN, kNaN, n};
  const double mx = sx / n, my = sy / n;
  double sxx = 0, sxy = 0, syy = 0;
  for (std::size_t i = 0; i < x.size() && i < y.size(); ++i)
    if (std::isfinite(x[i]) && std::isfinite(y[i])) {
      sxx += (x[i] - mx) * (x[i] - mx);
      sxy += (x[i] - mx) * (y[i] - my);
      syy += (y[i] - my) * (y[i] - my);
    }
  if (!(sxx > 0)) return {kNaN, kNaN, kNaN, n};
  const double slope = sxy / sxx;
  const double r2 = syy > 0 ? sxy * sxy / (sxx * syy) : 1.0;
  return {my - slope * mx, slope, r2, n};
}

double wrap_centered(double x, double period) {
  return x - period * std::floor(x / period + 0.5);
}

}  // namespace hf::analysis
