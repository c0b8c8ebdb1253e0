// Period detection on signals with known answers: the lagged (fixed-pair) correlation, Bartlett's band,
// the status rules on constructed autocorrelations, and sinusoids with noise, harmonics, white noise
// and a drift sampled every 0.002 in windows of 2 and 8 time units (the study's dt; its window is 2).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <string>

#include "period_detection.hpp"
#include "time_series.hpp"

using namespace hf::analysis;
constexpr double kPi = std::numbers::pi;
constexpr double kDt = 0.002;

namespace {
// Samples of a window of `window` time units, both ends included (2 units: 1001 samples).
std::size_t samples(double window) { return static_cast<std::size_t>(std::lround(window / kDt)) + 1; }

// The analysis's default longest lag: half the window.
std::size_t half_window(std::size_t n) { return (n - 1) / 2; }

std::vector<double> noisy_sinusoid(std::size_t n, double period, double noise, unsigned seed, double harmonic = 0) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> gauss(0, 1);
  std::vector<double> x(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double w = 2 * kPi * k * kDt / period;
    x[k] = std::sin(w + 0.3) + harmonic * std::sin(2 * w + 0.5) + noise * gauss(rng);
  }
  return x;
}

struct Found {
  PeriodSearch search;
  Autocorrelation a;
};
Found detect(const std::vector<double>& x, std::size_t longest_lag, double threshold = 0.5) {
  Found f{{}, autocorrelation({x.data(), x.size(), 1}, longest_lag)};
  f.search = find_period(f.a, bartlett_band(f.a), threshold);
  return f;
}

// A constructed autocorrelation: A(0) = 1, A(l) = amp cos(2 pi l / period) after, P pairs at every lag.
Autocorrelation cosine_autocorrelation(std::size_t longest_lag, double period, double amp, std::size_t pairs) {
  Autocorrelation a{std::vector<double>(longest_lag + 1), std::vector<std::size_t>(longest_lag + 1, pairs)};
  a.value[0] = 1;
  for (std::size_t l = 1; l <= longest_lag; ++l) a.value[l] = amp * std::cos(2 * kPi * l / period);
  return a;
}
}  // namespace

TEST(AnalysisAutocorrelation, FixedPairsGiveTheCosineOfTheLagForWholePeriods) {
  // T = 50 samples; the P = 500 samples of both segments hold whole periods, so each is a sinusoid of
  // zero mean and variance 1/2 and their correlation is (2/P) sum sin(wt) sin(w(t+l)) = cos(wl): the
  // double-frequency term sums to zero over P. With sum / (n - l) it would not (n - l = 510: 2e-3).
  std::vector<double> x(1000);
  for (std::size_t k = 0; k < x.size(); ++k) x[k] = 3 + std::sin(2 * kPi * k / 50.0 + 0.4);
  const Autocorrelation a = autocorrelation({x.data(), x.size(), 1}, 500);
  ASSERT_EQ(a.value.size(), 501u);
  for (std::size_t l = 0; l <= 500; ++l) {
    EXPECT_NEAR(a.value[l], std::cos(2 * kPi * l / 50.0), 1e-12) << l;
    EXPECT_EQ(a.pairs[l], 500u) << l;
  }
}

TEST(AnalysisAutocorrelation, MissingSamplesAreLeftOutOfThePairsTheyBelongTo) {
  // n = 11, L = 5: start times t = 0..5. Sample 2 missing: lag 0 loses t = 2, lag l >= 1 loses t = 2
  // and t = 2 - l when that is a start time.
  std::vector<double> x = {1, 4, NAN, 2, 8, 5, 3, 7, 1, 6, 2};
  const Autocorrelation a = autocorrelation({x.data(), x.size(), 1}, 5);
  const std::vector<std::size_t> expected = {5, 4, 4, 5, 5, 5};
  EXPECT_EQ(a.pairs, expected);
  // Lag 1: the Pearson correlation of x(t) and x(t + 1) over t = 0, 3, 4, 5 (t = 1 pairs with the
  // missing sample, t = 2 is it): (1, 4), (2, 8), (8, 5), (5, 3).
  const double u[] = {1, 2, 8, 5}, v[] = {4, 8, 5, 3};
  double mu = 0, mv = 0;
  for (int k = 0; k < 4; ++k) mu += u[k] / 4, mv += v[k] / 4;
  double cuv = 0, cuu = 0, cvv = 0;
  for (int k = 0; k < 4; ++k) cuv += (u[k] - mu) * (v[k] - mv), cuu += (u[k] - mu) * (u[k] - mu), cvv += (v[k] - mv) * (v[k] - mv);
  EXPECT_NEAR(a.value[1], cuv / std::sqrt(cuu * cvv), 1e-14);
  EXPECT_NEAR(a.value[0], 1.0, 1e-15);
  EXPECT_THROW(autocorrelation({x.data(), x.size(), 1}, 11), std::invalid_argument);
  EXPECT_THROW(autocorrelation({x.data(), x.size(), 1}, 0), std::invalid_argument);
}

TEST(AnalysisAutocorrelation, EachSegmentIsScaledByItselfSoAnAmplitudeDriftKeepsItWithinOne) {
  // A sinusoid whose amplitude grows tenfold over the window: a product normalised by the whole
  // window's variance would exceed 1 at a whole period; the correlation stays at most 1 and is 1 at 0.
  std::vector<double> x(1001);
  for (std::size_t k = 0; k < x.size(); ++k) x[k] = (1 + 9.0 * k / 1000) * std::sin(2 * kPi * k / 50.0);
  const Autocorrelation a = autocorrelation({x.data(), x.size(), 1}, 500);
  EXPECT_NEAR(a.value[0], 1.0, 1e-14);
  for (std::size_t l = 0; l <= 500; ++l) EXPECT_LE(a.value[l], 1.0 + 1e-14) << l;
  EXPECT_GT(a.value[50], 0.99);
}

TEST(AnalysisPeriodDetection, BartlettBandSumsTheSquaresOfTheZeroLagDecay) {
  // A first drops to zero at lag 3, so q = 2: band(1) has no sum, band(2) has A(1)^2, and from lag 3
  // on both A(1)^2 and A(2)^2 (the later lags are not the decay). P differs per lag.
  Autocorrelation a{{1, 0.6, 0.3, -0.2, 0.5, 0.1}, {100, 100, 90, 80, 80, 50}};
  EXPECT_EQ(zero_lag_decay(a.value), 2u);
  const std::vector<double> b = bartlett_band(a);
  EXPECT_TRUE(std::isnan(b[0]));
  EXPECT_NEAR(b[1], 1.96 * std::sqrt(1.0 / 100), 1e-15);
  EXPECT_NEAR(b[2], 1.96 * std::sqrt((1 + 2 * 0.36) / 90), 1e-15);
  for (std::size_t l : {3u, 4u, 5u})
    EXPECT_NEAR(b[l], 1.96 * std::sqrt((1 + 2 * (0.36 + 0.09)) / a.pairs[l]), 1e-15) << l;
}

TEST(AnalysisPeriodDetection, SearchBandFactorCoversTheIndependentLagsSearched) {
  // N = (L - q) / (q + 1) lags; z such that N standard normals stay below it with probability 0.95.
  auto phi = [](double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); };
  const double z500 = search_band_factor(500, 0);  // white noise: every lag its own
  EXPECT_NEAR(std::pow(phi(z500), 500), 0.95, 1e-9);
  EXPECT_GT(z500, 3.5);
  const double z4 = search_band_factor(500, 99);  // N = 401 / 100
  EXPECT_NEAR(std::pow(phi(z4), 4.01), 0.95, 1e-9);
  EXPECT_DOUBLE_EQ(search_band_factor(500, 400), 1.96);  // N = 1 would give 1.645: never below 1.96
}

TEST(AnalysisPeriodDetection, StatusRulesOnConstructedAutocorrelations) {
  // A = amp cos(2 pi l / 98): zero first crossed at l = 25 (24.5 is between samples), q = 24, peak at 98
  // exactly (the parabola over 86..110 is symmetric about it), band there 1.96 sqrt((1 + 2 amp^2 S) / P)
  // with S the sum of cos^2 over the decay.
  double sum = 0;
  for (int i = 1; i <= 24; ++i) sum += std::pow(std::cos(2 * kPi * i / 98), 2);
  auto band_at_peak = [&](double amp, double pairs) { return 1.96 * std::sqrt((1 + 2 * amp * amp * sum) / pairs); };
  struct Case {
    const char* why;
    std::size_t longest_lag;
    double amp;
    std::size_t pairs;
    PeriodStatus status;
  };
  const Case cases[] = {
      {"periodic: many pairs, a narrow band", 300, 1.0, 4000, PeriodStatus::periodic},
      {"not_significant: the same peak from 40 pairs", 300, 1.0, 40, PeriodStatus::not_significant},
      {"below_threshold: 0.3 stands out of the noise of 4000 pairs, not above 0.5", 300, 0.3, 4000,
       PeriodStatus::below_threshold},
      {"none: 0.04 is inside the search band", 300, 0.04, 4000, PeriodStatus::none},
      {"edge: lags up to 90 only, A still rising there at cos(2 pi 90/98) = 0.87", 90, 1.0, 4000, PeriodStatus::edge}};
  EXPECT_GT(band_at_peak(1.0, 40), 1.0);
  // 0.04 is above the pointwise band (0.032) and below the search band (0.046): only the latter drops it.
  EXPECT_GT(0.04, band_at_peak(0.04, 4000));
  EXPECT_LT(0.04, band_at_peak(0.04, 4000) * search_band_factor(300, 24) / 1.96);
  for (const Case& c : cases) {
    SCOPED_TRACE(c.why);
    const Autocorrelation a = cosine_autocorrelation(c.longest_lag, 98, c.amp, c.pairs);
    const PeriodSearch p = find_period(a, bartlett_band(a), 0.5);
    EXPECT_EQ(p.status, c.status);
    if (c.status == PeriodStatus::edge) {
      EXPECT_TRUE(std::isnan(p.lag) && std::isnan(p.value) && std::isnan(p.band));  // never the edge lag
      continue;
    }
    // none: no period, but where the highest maximum is and how high (the study plots it).

    EXPECT_NEAR(p.lag, 98, 1e-6);
    EXPECT_NEAR(p.value, c.amp, 1e-9);
    EXPECT_NEAR(p.band, band_at_peak(c.amp, static_cast<double>(c.pairs)), 1e-12);
  }
  EXPECT_STREQ(status_name(PeriodStatus::not_significant), "not_significant");
}

TEST(AnalysisPeriodDetection, NoisySinusoidsInWindowsOfTwoAndEightTimeUnits) {
  // x = sin(2 pi t / T + 0.3) + 0.3 N(0, 1) (noise std 0.3 of the amplitude, seeded), lags up to half
  // the window. Found within 1 % of T, or refused: T = 1.5 in 2 units (longest lag 1.0) has A rising
  // from its trough at 0.75 to cos(2 pi / 1.5) = -0.5 at the last lag: no peak in the searched range,
  // and that rising end is no peak either (below the threshold and the search band), so "none".
  struct Case {
    double period, window;
    PeriodStatus status;
  };
  for (const Case c : {Case{0.05, 2, PeriodStatus::periodic}, Case{0.05, 8, PeriodStatus::periodic},
                       Case{0.2, 2, PeriodStatus::periodic}, Case{0.2, 8, PeriodStatus::periodic},
                       Case{0.7, 2, PeriodStatus::periodic}, Case{0.7, 8, PeriodStatus::periodic},
                       Case{1.5, 2, PeriodStatus::none}, Case{1.5, 8, PeriodStatus::periodic}}) {
    SCOPED_TRACE("T = " + std::to_string(c.period) + " in a window of " + std::to_string(c.window));
    const std::size_t n = samples(c.window);
    const Found f = detect(noisy_sinusoid(n, c.period, 0.3, 11), half_window(n));
    EXPECT_EQ(status_name(f.search.status), std::string(status_name(c.status)));
    if (c.status != PeriodStatus::periodic) continue;
    EXPECT_NEAR(f.search.lag * kDt, c.period, 0.01 * c.period);
    // Signal variance 1/2 against noise variance 0.09: A(T) near 0.5 / 0.59 = 0.85.
    EXPECT_NEAR(f.search.value, 0.5 / 0.59, 0.08);
    EXPECT_GT(f.search.value, f.search.band);
  }
}

TEST(AnalysisPeriodDetection, PeriodBeyondTheLongestLagIsAtTheEdge) {
  // T = 1.1 in 2 units: A climbs to cos(2 pi / 1.1) * 0.85 = 0.71 at the longest lag 1.0 and would be
  // the dominant peak there: "edge", with no lag reported.
  const std::size_t n = samples(2);
  const Found f = detect(noisy_sinusoid(n, 1.1, 0.3, 5), half_window(n));
  EXPECT_EQ(f.search.status, PeriodStatus::edge);
  EXPECT_TRUE(std::isnan(f.search.lag));
}

TEST(AnalysisPeriodDetection, MultiplesAndAStrongSecondHarmonicLeaveTheFundamental) {
  const std::size_t n = samples(8), L = half_window(n);
  {
    SCOPED_TRACE("a sinusoid peaks again at 2T and 3T about as high: T is reported");
    const Found f = detect(noisy_sinusoid(n, 0.2, 0, 1), L);
    for (int m = 1; m <= 3; ++m) EXPECT_GT(value_at(f.a.value, m * 0.2 / kDt), 0.99) << m;
    EXPECT_EQ(f.search.status, PeriodStatus::periodic);
    EXPECT_NEAR(f.search.lag * kDt, 0.2, 0.01 * 0.2);
  }
  {
    // sin(wt) + 2 sin(2wt + 0.5) + 0.3 noise: A(l) = (cos wl / 2 + 2 cos 2wl) / 2.59, so A(T/2) = 1.5 / 2.59
    // = 0.58 is a local maximum above the threshold, A(T) = 2.5 / 2.59 = 0.97.
    SCOPED_TRACE("a second harmonic twice the fundamental: the T/2 maximum is not the period");
    const Found f = detect(noisy_sinusoid(n, 0.2, 0.3, 3, 2.0), L);
    const auto half = static_cast<std::size_t>(std::lround(0.1 / kDt));
    EXPECT_GT(f.a.value[half], f.a.value[half - 3]);
    EXPECT_GT(f.a.value[half], f.a.value[half + 3]);
    EXPECT_NEAR(f.a.value[half], 1.5 / 2.59, 0.05);
    EXPECT_GT(f.a.value[half], 0.5);
    EXPECT_EQ(f.search.status, PeriodStatus::periodic);
    EXPECT_NEAR(f.search.lag * kDt, 0.2, 0.01 * 0.2);
    EXPECT_NEAR(f.search.value, 2.5 / 2.59, 0.05);
  }
}

TEST(AnalysisPeriodDetection, WhiteNoiseAndADriftHaveNoPeriod) {
  for (double window : {2.0, 8.0}) {
    SCOPED_TRACE("window " + std::to_string(window));
    const std::size_t n = samples(window), L = half_window(n);
    std::mt19937_64 rng(23);
    std::normal_distribution<double> gauss(0, 1);
    std::vector<double> white(n), drift(n);
    for (std::size_t k = 0; k < n; ++k) {
      white[k] = gauss(rng);
      drift[k] = 0.5 + 0.01 * k;
    }
    const Found w = detect(white, L);
    EXPECT_EQ(w.search.status, PeriodStatus::none);
    // White noise still has a highest maximum after the decay: reported, below the search band.
    ASSERT_TRUE(std::isfinite(w.search.lag));
    EXPECT_LT(w.search.value, 0.5);
    EXPECT_LT(w.search.value, w.search.band * search_band_factor(L, zero_lag_decay(w.a.value)) / 1.96);
    EXPECT_NEAR(w.search.value, value_at(w.a.value, w.search.lag), 1e-12);
    // Two segments of a straight line are perfectly correlated at every lag: A never decays, no peak.
    const Found d = detect(drift, L);
    EXPECT_EQ(d.search.status, PeriodStatus::none);
    EXPECT_TRUE(std::isnan(d.search.lag) && std::isnan(d.search.value));  // no maximum at all
    for (std::size_t l = 0; l <= L; ++l) EXPECT_NEAR(d.a.value[l], 1.0, 1e-12) << l;
  }
}
