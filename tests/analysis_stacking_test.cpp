// Stacking, phase and time-series tools on signals with closed-form answers (the autocorrelation and
// the period: analysis_period_detection_test).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "stacking.hpp"
#include "time_series.hpp"

using namespace hf::analysis;
constexpr double kPi = std::numbers::pi;

namespace {
std::vector<double> sinusoid(std::size_t n, double dt, double period, double mean, double amp, double phase) {
  std::vector<double> s(n);
  for (std::size_t k = 0; k < n; ++k) s[k] = mean + amp * std::sin(2 * kPi * k * dt / period + phase);
  return s;
}
}  // namespace

TEST(AnalysisStacking, PureSinusoidStacksToItself) {
  // T = 0.0937 is not a multiple of dt: the stack interpolates between samples. Linear interpolation of
  // a sinusoid errs by at most amp (omega dt)^2 / 8 = 2.2e-3 amp here.
  const double dt = 0.002, T = 0.0937, amp = 0.3, mean = 1.2, phase = 0.7;
  const auto s = sinusoid(600, dt, T, mean, amp, phase);
  const StackSettings st{dt, T, 10, 40};
  const auto w = stack({{s.data(), s.size(), 1}}, st);
  ASSERT_EQ(w.size(), 40u);
  const double bound = amp * std::pow(2 * kPi * dt / T, 2) / 8 + 1e-12;
  for (int j = 0; j < 40; ++j) EXPECT_NEAR(w[j], mean + amp * std::sin(2 * kPi * j / 40.0 + phase), bound) << j;
  EXPECT_NEAR(first_harmonic_amplitude(w), amp, bound);
}

TEST(AnalysisStacking, AveragesHalfPlanesAndCancelsOppositeNoise) {
  // Two signals with opposite perturbations stack to the common sinusoid.
  const double dt = 0.002, T = 0.1;
  auto a = sinusoid(600, dt, T, 0, 1, 0), b = a;
  for (std::size_t k = 0; k < a.size(); ++k) {
    a[k] += 0.5 * std::cos(37.0 * k);
    b[k] -= 0.5 * std::cos(37.0 * k);
  }
  const auto w = stack({{a.data(), a.size(), 1}, {b.data(), b.size(), 1}}, {dt, T, 10, 50});
  for (int j = 0; j < 50; ++j) EXPECT_NEAR(w[j], std::sin(2 * kPi * j / 50.0), 1e-9);
}

TEST(AnalysisStacking, PeriodsAvailableIsLimitedByTheSignal) {
  EXPECT_EQ(periods_available(501, 0.002, 0.1, 10), 10);
  EXPECT_EQ(periods_available(300, 0.002, 0.1, 10), 5);
  EXPECT_EQ(periods_available(300, 0.002, NAN, 10), 0);
}

TEST(AnalysisStacking, PhaseLagOfShiftedWaveforms) {
  // b(phi) = a(phi - 0.23 T): b lags a by +0.23; the reverse is -0.23.
  std::vector<double> a(64), b(64);
  for (int j = 0; j < 64; ++j) {
    a[j] = std::sin(2 * kPi * j / 64.0) + 0.3 * std::sin(4 * kPi * j / 64.0);
    b[j] = std::sin(2 * kPi * (j / 64.0 - 0.23)) + 0.3 * std::sin(4 * kPi * (j / 64.0 - 0.23));
  }
  EXPECT_NEAR(phase_lag_fraction(a, b), 0.23, 1e-12);
  EXPECT_NEAR(phase_lag_fraction(b, a), -0.23, 1e-12);
}

TEST(AnalysisStacking, LagIsWrappedIntoMinusHalfToHalfWithAntiPhaseAtPlusHalf) {
  EXPECT_DOUBLE_EQ(wrap_lag_fraction(0.5), 0.5);
  EXPECT_DOUBLE_EQ(wrap_lag_fraction(-0.5), 0.5);
  EXPECT_NEAR(wrap_lag_fraction(-0.5 - 1e-12), 0.5, 1e-11);
  EXPECT_DOUBLE_EQ(wrap_lag_fraction(-0.5 + 1e-12), 0.5);  // round-off of an anti-phase pair: +1/2
  EXPECT_NEAR(wrap_lag_fraction(0.7), -0.3, 1e-15);
  EXPECT_NEAR(wrap_lag_fraction(1.2), 0.2, 1e-15);
  EXPECT_DOUBLE_EQ(wrap_lag_fraction(-0.2), -0.2);
  EXPECT_DOUBLE_EQ(wrap_lag_fraction(-0.4999), -0.4999);
  // Anti-phase waveforms: +1/2 whichever is taken first, never -1/2.
  std::vector<double> a(64), b(64);
  for (int j = 0; j < 64; ++j) {
    a[j] = std::sin(2 * kPi * j / 64.0 + 0.1);
    b[j] = -a[j];
  }
  EXPECT_NEAR(phase_lag_fraction(a, b), 0.5, 1e-12);
  EXPECT_NEAR(phase_lag_fraction(b, a), 0.5, 1e-12);
  EXPECT_EQ(lag_text(phase_lag_fraction(a, b), "velocity", "coordination"), "velocity lags coordination by 0.50 T");
}

TEST(AnalysisStacking, LagTextSaysLagsForPositiveAndLeadsForNegative) {
  EXPECT_EQ(lag_text(0.2, "velocity", "coordination"), "velocity lags coordination by 0.20 T");
  EXPECT_EQ(lag_text(-0.2, "velocity", "coordination"), "velocity leads coordination by 0.20 T");
  EXPECT_EQ(lag_text(NAN, "velocity", "coordination"), "no lag: no period to stack over");
}

TEST(AnalysisStacking, ArrivalOfExtremaOfCosine) {
  // cos(2 pi (phi - 0.3)) peaks at 0.3 T and is lowest at 0.8 T; 0.3 T lies between bins.
  const double T = 0.1;
  std::vector<double> w(50);
  for (int j = 0; j < 50; ++j) w[j] = std::cos(2 * kPi * (j / 50.0 - 0.3037));
  // A parabola through three samples of a cosine 1/50 of a period apart locates its top within 1e-4 T.
  EXPECT_NEAR(arrival_of_maximum(w, T), 0.3037 * T, 1e-4 * T);
  EXPECT_NEAR(arrival_of_minimum(w, T), 0.8037 * T, 1e-4 * T);
}

TEST(AnalysisTimeSeries, NormalisedHasZeroMeanUnitVarianceAndSkipsMissing) {
  std::vector<double> s = {1, 4, NAN, 2, 8, 5};
  const auto q = normalised({s.data(), s.size(), 1});
  double m = 0, v = 0;
  int n = 0;
  for (double x : q)
    if (std::isfinite(x)) {
      m += x;
      v += x * x;
      ++n;
    }
  EXPECT_EQ(n, 5);
  EXPECT_NEAR(m / n, 0, 1e-14);
  EXPECT_NEAR(v / n, 1, 1e-14);
  EXPECT_TRUE(std::isnan(q[2]));
}

TEST(AnalysisTimeSeries, LinearFitOfExactLine) {
  const LinearFit f = linear_fit({0, 1, 2, 3}, {1, 3, 5, 7});
  EXPECT_NEAR(f.slope, 2, 1e-14);
  EXPECT_NEAR(f.intercept, 1, 1e-14);
  EXPECT_NEAR(f.r2, 1, 1e-14);
  EXPECT_NEAR(wrap_centered(0.07, 0.1), -0.03, 1e-15);
}
