#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "core/config.hpp"

namespace hf {

// Grain diameters of a generated sample, from the [sample] keys.
//
// Distributions (mean m = sample.mean_diameter, coefficient of variation c):
//  - uniform:        d uniform on [m (1 - c sqrt 3), m (1 + c sqrt 3)]; c < 1/sqrt(3) ~ 0.577
//                    (at 1/sqrt(3) the smallest grain has zero size).
//  - uniform_volume: d^3 uniform on [a^3, b^3] (each grain volume equally likely), a, b solved
//                    for mean m and COV c; it cannot exceed c = 0.2582 (reached at a = 0).
//  - lognormal:      ln d normal, truncated to [0.2 m, 5 m] (rejection: draws outside are
//                    redrawn), its (mu, sigma) solved so that the truncated distribution has
//                    mean m and COV c exactly; reaches c = 0.8 (sigma ~ 0.86). The truncation
//                    keeps the lightest grain at 0.008 m^3 of the mean's mass, so the time
//                    step's stability limit stays at dt ~ 1.5e-4 for kn = 1e5, and no giant
//                    grains (5 m) block the outlet.
// Draws come from std::mt19937_64(sample.seed) in grain order, one after the other, turned
// into doubles by hand (not by <random>'s distributions, whose algorithms are unspecified),
// so a sample is determined by the config and the seed on every platform.
struct SampleSpec {
  std::string distribution = "uniform";
  std::size_t grains = 0;
  double mean = 1, cov = 0;
  std::uint64_t seed = 1;
};

struct Sample {
  std::vector<double> diameter;  // index = grain id
  double realised_mean = 0, realised_cov = 0, min = 0, max = 0;
};

// Throws ConfigError naming sample.cov_diameter (with the distribution's limit) when the
// distribution cannot reach it.
SampleSpec sample_spec_from_config(const Config& config);
Sample draw_sample(const SampleSpec& spec);

// Mean and COV (population std / mean) of a set of diameters.
void diameter_statistics(const std::vector<double>& d, double& mean, double& cov);

// The largest COV each distribution reaches with a positive smallest grain.
double max_cov(const std::string& distribution);

}  // namespace hf
