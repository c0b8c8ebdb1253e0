#pragma once
#include <vector>

namespace hf::analysis {

// Mass-conserving truncated Gaussian: K(r) = exp(-r^2 / (2 sigma^2)) / Z for r < cutoff, 0 beyond,
// with Z the integral of the truncated Gaussian over the ball of radius `cutoff`, so that the kernel
// integrates to one and sum_i V_i K(|x - x_i|) returns phi inside a uniform packing of solid fraction phi.
// Evaluated from a table in r^2 (linear interpolation, relative error below 1e-6 for the defaults).
class TruncatedGaussianKernel {
 public:
  TruncatedGaussianKernel(double sigma, double cutoff, int table_size = 8192);
  double cutoff() const { return cutoff_; }
  double sigma() const { return sigma_; }
  double normalisation() const { return z_; }
  double exact(double r2) const;  // the closed form, for tests
  double operator()(double r2) const {
    const double s = (r2 < cutoff2_ ? r2 : cutoff2_) * inv_step_;
    const int i = static_cast<int>(s);
    const double f = s - i;
    const double v = table_[i] + f * (table_[i + 1] - table_[i]);
    return r2 < cutoff2_ ? v : 0.0;
  }

 private:
  double sigma_, cutoff_, cutoff2_, z_, inv_step_;
  std::vector<double> table_;
};

}  // namespace hf::analysis
