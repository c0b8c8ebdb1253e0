// Generated samples: the realised mean and COV match the request for each distribution,
// a run is determined by its seed, and COVs a distribution cannot reach are refused
// naming sample.cov_diameter.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/sample.hpp"

namespace hf {
namespace {

Config with(const std::string& dist, const std::string& cov, std::size_t n = 40000) {
  Config c;
  c.set("sample.distribution", dist);
  c.set("sample.cov_diameter", cov);
  c.set("sample.grains", std::to_string(n));
  return c;
}

// With N = 40,000 draws the standard error of the sample COV is below c / sqrt(2N) ~ 0.0035 c
// (0.0045 c for the skewed lognormal); 2% relative is more than 4 standard errors.
TEST(RunSample, RealisedMeanAndCovMatchTheRequestForEachDistribution) {
  struct Case {
    const char* dist;
    double cov;
  } cases[] = {{"uniform", 0.2}, {"uniform", 0.4}, {"uniform", 0.55}, {"uniform_volume", 0.1},
               {"uniform_volume", 0.25}, {"lognormal", 0.2}, {"lognormal", 0.4}, {"lognormal", 0.6},
               {"lognormal", 0.8}};
  for (const auto& k : cases) {
    const Sample s = draw_sample(sample_spec_from_config(with(k.dist, std::to_string(k.cov))));
    ASSERT_EQ(s.diameter.size(), 40000u);
    EXPECT_NEAR(s.realised_mean, 1.0, 0.01) << k.dist << ' ' << k.cov;
    EXPECT_NEAR(s.realised_cov, k.cov, 0.02 * k.cov) << k.dist << ' ' << k.cov;
    EXPECT_GT(s.min, 0) << k.dist;
    if (std::string(k.dist) == "lognormal") {
      EXPECT_GE(s.min, 0.2);
      EXPECT_LE(s.max, 5.0);
    }
    if (std::string(k.dist) == "uniform") {
      EXPECT_GE(s.min, 1 - k.cov * std::sqrt(3.0));
      EXPECT_LE(s.max, 1 + k.cov * std::sqrt(3.0));
    }
  }
  const Sample mono = draw_sample(sample_spec_from_config(with("lognormal", "0", 100)));
  EXPECT_EQ(mono.realised_cov, 0.0);
  EXPECT_EQ(mono.min, 1.0);
}

TEST(RunSample, SameSeedSameSampleOtherSeedOtherSample) {
  Config c = with("lognormal", "0.4", 1000);
  const Sample a = draw_sample(sample_spec_from_config(c)), b = draw_sample(sample_spec_from_config(c));
  EXPECT_EQ(a.diameter, b.diameter);
  c.set("sample.seed", "2");
  EXPECT_NE(draw_sample(sample_spec_from_config(c)).diameter, a.diameter);
}

void expect_refused(const std::string& dist, const std::string& cov, const std::string& limit_text) {
  try {
    sample_spec_from_config(with(dist, cov));
    ADD_FAILURE() << dist << " accepted COV " << cov;
  } catch (const ConfigError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("sample.cov_diameter"), std::string::npos) << m;
    EXPECT_NE(m.find("'" + cov + "'"), std::string::npos) << m;
    EXPECT_NE(m.find(limit_text), std::string::npos) << m;
  }
}

TEST(RunSample, CovBeyondWhatTheDistributionReachesIsRefusedNamingTheKey) {
  expect_refused("uniform", "0.6", "1/sqrt(3)");
  expect_refused("uniform", "0.8", "0.577");
  expect_refused("uniform_volume", "0.3", "0.2582");
  EXPECT_NO_THROW(sample_spec_from_config(with("uniform", "0.577")));
  EXPECT_NO_THROW(sample_spec_from_config(with("lognormal", "0.8")));
  EXPECT_NEAR(max_cov("uniform"), 1 / std::sqrt(3.0), 1e-15);
  EXPECT_NEAR(max_cov("uniform_volume"), std::sqrt(0.6 - 0.5625) / 0.75, 1e-9);  // d^3 uniform on [0, 1]
}

}  // namespace
}  // namespace hf
