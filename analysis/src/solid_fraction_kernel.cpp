#include "solid_fraction_kernel.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace hf::analysis {

TruncatedGaussianKernel::TruncatedGaussianKernel(double sigma, double cutoff, int table_size)
    : sigma_(sigma), cutoff_(cutoff), cutoff2_(cutoff * cutoff) {
  if (!(sigma > 0) || !(cutoff > 0))
    throw std::invalid_argument("solid fraction kernel: sigma (" + std::to_string(sigma) + ") and cut-off (" +
                                std::to_string(cutoff) + ") must be > 0");
  // Z = int_0^c 4 pi r^2 exp(-r^2/2s^2) dr = (2 pi s^2)^{3/2} [erf(c/(sqrt2 s)) - sqrt(2/pi) (c/s) exp(-c^2/2s^2)]
  const double a = cutoff / sigma;
  z_ = std::pow(2 * std::numbers::pi * sigma * sigma, 1.5) *
       (std::erf(a / std::numbers::sqrt2) - std::sqrt(2 / std::numbers::pi) * a * std::exp(-0.5 * a * a));
  inv_step_ = table_size / cutoff2_;
  table_.resize(table_size + 2);
  for (int i = 0; i < table_size + 2; ++i) table_[i] = std::exp(-0.5 * (i / inv_step_) / (sigma * sigma)) / z_;
}

double TruncatedGaussianKernel::exact(double r2) const {
  return r2 < cutoff2_ ? std::exp(-0.5 * r2 / (sigma_ * sigma_)) / z_ : 0.0;
}

}  // namespace hf::analysis
