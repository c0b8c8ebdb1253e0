#include "stacking.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

namespace hf::analysis {
namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double interpolate(const SignalView& s, double position) {
  if (position < 0) return kNaN;
  const auto i = static_cast<std::size_t>(position);
  if (i + 1 >= s.n) return i + 1 == s.n && position == static_cast<double>(i) ? s[i] : kNaN;
  const double f = position - i;
  return s[i] + f * (s[i + 1] - s[i]);
}

double arrival_of_extremum(const std::vector<double>& w, double period, double sign) {
  const int n = static_cast<int>(w.size());
  int best = -1;
  for (int j = 0; j < n; ++j)
    if (std::isfinite(w[j]) && (best < 0 || sign * w[j] > sign * w[best])) best = j;
  if (best < 0) return kNaN;
  const double a = w[(best - 1 + n) % n], b = w[best], c = w[(best + 1) % n];
  double shift = 0;
  const double denom = a - 2 * b + c;
  if (std::isfinite(a) && std::isfinite(c) && sign * denom < 0) shift = 0.5 * (a - c) / denom;
  double t = (best + shift) * period / n;
  t -= period * std::floor(t / period);
  return t;
}
}  // namespace

int periods_available(std::size_t samples, double dt, double period, int wanted) {
  if (!(period > 0) || !(dt > 0) || samples < 2) return 0;
  const int fit = static_cast<int>(std::floor((samples - 1) * dt / period + 1e-9));
  return std::min(fit, wanted);
}

std::vector<double> stack(const std::vector<SignalView>& signals, const StackSettings& s) {
  std::vector<double> w(std::max(s.bins, 1), kNaN);
  if (signals.empty() || !(s.period > 0) || !(s.dt > 0)) return w;
  const int periods = periods_available(signals.front().n, s.dt, s.period, s.periods);
  for (int j = 0; j < s.bins; ++j) {
    double sum = 0;
    int count = 0;
    for (int k = 0; k < periods; ++k) {
      const double position = (k * s.period + j * s.period / s.bins) / s.dt;
      for (const SignalView& sig : signals) {
        const double v = interpolate(sig, position);
        if (std::isfinite(v)) {
          sum += v;
          ++count;
        }
      }
    }
    if (count > 0) w[j] = sum / count;
  }
  return w;
}

namespace {
void first_harmonic(const std::vector<double>& w, double& c, double& s) {
  c = s = 0;
  const int n = static_cast<int>(w.size());
  int used = 0;
  for (int j = 0; j < n; ++j)
    if (std::isfinite(w[j])) {
      const double a = 2 * std::numbers::pi * j / n;
      c += w[j] * std::cos(a);
      s += w[j] * std::sin(a);
      ++used;
    }
  if (used == 0) c = s = kNaN;
  else {
    c *= 2.0 / used;
    s *= 2.0 / used;
  }
}
}  // namespace

double first_harmonic_phase(const std::vector<double>& waveform) {
  double c, s;
  first_harmonic(waveform, c, s);
  double theta = std::atan2(s, c);
  if (theta < 0) theta += 2 * std::numbers::pi;
  return theta;
}

double first_harmonic_amplitude(const std::vector<double>& waveform) {
  double c, s;
  first_harmonic(waveform, c, s);
  return std::hypot(c, s);
}

double arrival_of_maximum(const std::vector<double>& waveform, double period) {
  return arrival_of_extremum(waveform, period, +1);
}

double arrival_of_minimum(const std::vector<double>& waveform, double period) {
  return arrival_of_extremum(waveform, period, -1);
}

double phase_lag_fraction(const std::vector<double>& a, const std::vector<double>& b) {
  const double d = (first_harmonic_phase(b) - first_harmonic_phase(a)) / (2 * std::numbers::pi);
  return wrap_lag_fraction(d);
}

double wrap_lag_fraction(double x) {
  constexpr double kRoundOff = 1e-9;
  const double y = x - std::ceil(x - 0.5 - kRoundOff);  // in (-1/2 + 1e-9, 1/2 + 1e-9]
  return std::min(y, 0.5);
}

std::string lag_text(double fraction, const std::string& later, const std::string& earlier) {
  if (!std::isfinite(fraction)) return "no lag: no period to stack over";
  char b[32];
  std::snprintf(b, sizeof b, "%.2f", std::abs(fraction));
  return later + (fraction >= 0 ? " lags " : " leads ") + earlier + " by " + b + " T";
}

}  // namespace hf::analysis
