#include "validate/validation_case.hpp"

#include <cmath>

namespace hf::validate {

ValidationRow make_row(std::string case_name, std::string quantity, double measured, double exact,
                       double tolerance, double scale) {
  const double s = scale > 0 ? scale : std::abs(exact);
  const double err = s > 0 ? std::abs(measured - exact) / s : std::abs(measured - exact);
  // A NaN measurement fails: !(err <= tol) rather than err > tol.
  return {std::move(case_name), std::move(quantity), measured, exact, err, tolerance, err <= tolerance};
}

}  // namespace hf::validate
