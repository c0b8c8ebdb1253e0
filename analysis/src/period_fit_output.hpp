#pragma once
// The period fit (period_power_law.hpp) as it leaves the program: a group of an HDF5 file,
// period_fit.json, and the lines the study command prints. A standard error that is undefined
// (0 degrees of freedom) is NaN in HDF5, null in JSON and the word "undefined" in the text.
#include <hdf5.h>

#include <string>

#include "period_power_law.hpp"

namespace hf::analysis {

// /period_fit: attributes status, refusal, a, b, c, log_c, se_*, residual_variance,
// degrees_of_freedom, uncertainty, unusable; datasets used/kn, used/height, used/period (the
// points in the fit; used's attribute labels names them, one a line).
void write_period_fit_h5(hid_t file, const PeriodPowerLaw& fit);
std::string period_fit_json(const PeriodPowerLaw& fit);
std::string period_fit_text(const PeriodPowerLaw& fit);

}  // namespace hf::analysis
