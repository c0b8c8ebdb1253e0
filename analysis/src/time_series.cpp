#include "time_series.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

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

Autocorrelation autocorrelation(SignalView s, std::size_t longest_lag) {
  if (longest_lag < 1 || longest_lag >= s.n)
    throw std::invalid_argument("autocorrelation: longest lag " + std::to_string(longest_lag) + " samples: accepted range [1, " +
                                std::to_string(s.n > 0 ? s.n - 1 : 0) + "] for a signal of " + std::to_string(s.n) + " samples");
  const std::size_t L = longest_lag, P = s.n - L;
  // Missing samples (and a signal without variance) become 0 with a presence mask of 0: the sums then
  // run without branches, and the mask's own products count the pairs.
  std::vector<double> q = normalised(s), present(s.n);
  bool complete = true;
  for (std::size_t k = 0; k < s.n; ++k) {
    present[k] = std::isfinite(q[k]) ? 1.0 : 0.0;
    if (present[k] == 0.0) {
      q[k] = 0;
      complete = false;
    }
  }
  Autocorrelation a{std::vector<double>(L + 1, kNaN), std::vector<std::size_t>(L + 1, P)};
  // Complete signals: the segments' sums from prefix sums, only the cross sum per lag.
  std::vector<double> sum1(s.n + 1, 0.0), sum2(s.n + 1, 0.0);
  for (std::size_t k = 0; k < s.n; ++k) sum1[k + 1] = sum1[k] + q[k], sum2[k + 1] = sum2[k] + q[k] * q[k];
  for (std::size_t l = 0; l <= L; ++l) {
    double sx = sum1[P], sxx = sum2[P], sy = sum1[l + P] - sum1[l], syy = sum2[l + P] - sum2[l], sxy = 0, n = P;
    for (std::size_t t = 0; t < P; ++t) sxy += q[t] * q[t + l];
    if (!complete) {
      // Each segment's sums over the pairs where the other sample is present too.
      sx = sxx = sy = syy = n = 0;
      for (std::size_t t = 0; t < P; ++t) {
        const double mx = present[t + l], my = present[t];
        n += mx * my;
        sx += mx * q[t], sxx += mx * q[t] * q[t];
        sy += my * q[t + l], syy += my * q[t + l] * q[t + l];
      }
      a.pairs[l] = static_cast<std::size_t>(n);
    }
    if (!(n > 1)) continue;
    const double vx = sxx - sx * sx / n, vy = syy - sy * sy / n;
    if (vx > 0 && vy > 0) a.value[l] = (sxy - sx * sy / n) / std::sqrt(vx * vy);
  }
  return a;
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
