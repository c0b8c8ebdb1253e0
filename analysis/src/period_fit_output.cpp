#include "period_fit_output.hpp"

#include <cmath>
#include <sstream>

#include "hdf5_util.hpp"
#include "json_text.hpp"

namespace hf::analysis {
namespace {

const char* kModel = "T = c * k_n^a * H^b";
const char* kMethod =
    "linear least squares on log T = log c + a log k_n + b log H over the periodic points of the series varying "
    "contact.kn and hopper.height (T = period_velocity); se from s^2 (X^T X)^-1, s^2 = RSS / (n - 3); "
    "se(c) = c se(log c)";

std::string uncertainty(const PeriodPowerLaw& f) {
  if (!f.fitted) return "none: no fit";
  return f.uncertainty_defined() ? "defined" : "undefined: 0 degrees of freedom (3 points, an exact fit)";
}

std::string unusable_lines(const PeriodPowerLaw& f) {
  std::string s;
  for (const auto& u : f.unusable) s += u.label + ": " + u.why + "\n";
  return s;
}

// "-0.5 +- 0.012" or "-0.5 (standard error undefined: 0 degrees of freedom)"
std::string with_error(double v, double se, bool defined) {
  std::ostringstream os;
  os.precision(6);
  os << v;
  if (defined)
    os << " +- " << se;
  else
    os << " (standard error undefined: 0 degrees of freedom)";
  return os.str();
}

}  // namespace

void write_period_fit_h5(hid_t file, const PeriodPowerLaw& f) {
  H5Id g = create_group(file, "/period_fit");
  write_string_attribute(g, "model", kModel);
  write_string_attribute(g, "method", kMethod);
  write_string_attribute(g, "status", f.fitted ? "fitted" : "refused");
  write_string_attribute(g, "refusal", f.refusal);
  write_string_attribute(g, "uncertainty", uncertainty(f));
  write_string_attribute(g, "unusable", unusable_lines(f));
  const double nan = NAN;
  for (const auto& [name, v] : {std::pair{"a", f.a}, {"b", f.b}, {"c", f.c}, {"log_c", f.log_c}, {"se_a", f.se_a},
                                {"se_b", f.se_b}, {"se_c", f.se_c}, {"se_log_c", f.se_log_c},
                                {"residual_variance", f.residual_variance}})
    write_double_attribute(g, name, f.fitted ? v : nan);
  write_double_attribute(g, "degrees_of_freedom", f.fitted ? f.degrees_of_freedom : nan);
  H5Id used = create_group(g, "used");
  std::vector<double> kn, h, t;
  std::string labels;
  for (const auto& p : f.used) {
    kn.push_back(p.kn);
    h.push_back(p.height);
    t.push_back(p.period);
    labels += p.label + "\n";
  }
  write_doubles(used, "kn", kn, {kn.size()});
  write_doubles(used, "height", h, {h.size()});
  write_doubles(used, "period", t, {t.size()});
  write_string_attribute(used, "labels", labels);
}

std::string period_fit_json(const PeriodPowerLaw& f) {
  auto num = [&](double v) { return f.fitted ? json_number(v, 17) : std::string("null"); };
  std::ostringstream os;
  os << "{\n  \"model\": " << json_string(kModel) << ",\n  \"method\": " << json_string(kMethod)
     << ",\n  \"status\": " << json_string(f.fitted ? "fitted" : "refused") << ",\n  \"refusal\": "
     << json_string(f.refusal) << ",\n  \"uncertainty\": " << json_string(uncertainty(f));
  for (const auto& [name, v] : {std::pair{"a", f.a}, {"b", f.b}, {"c", f.c}, {"log_c", f.log_c}, {"se_a", f.se_a},
                                {"se_b", f.se_b}, {"se_c", f.se_c}, {"se_log_c", f.se_log_c},
                                {"residual_variance", f.residual_variance}})
    os << ",\n  \"" << name << "\": " << num(v);
  os << ",\n  \"degrees_of_freedom\": " << (f.fitted ? std::to_string(f.degrees_of_freedom) : "null")
     << ",\n  \"used\": [";
  for (std::size_t i = 0; i < f.used.size(); ++i)
    os << (i ? ",\n" : "\n") << "    {\"label\": " << json_string(f.used[i].label)
       << ", \"k_n\": " << json_number(f.used[i].kn, 17) << ", \"H\": " << json_number(f.used[i].height, 17)
       << ", \"T\": " << json_number(f.used[i].period, 17) << "}";
  os << (f.used.empty() ? "]" : "\n  ]") << ",\n  \"unusable\": [";
  for (std::size_t i = 0; i < f.unusable.size(); ++i)
    os << (i ? ",\n" : "\n") << "    {\"label\": " << json_string(f.unusable[i].label)
       << ", \"why\": " << json_string(f.unusable[i].why) << "}";
  os << (f.unusable.empty() ? "]" : "\n  ]") << "\n}\n";
  return os.str();
}

std::string period_fit_text(const PeriodPowerLaw& f) {
  std::ostringstream os;
  if (!f.fitted) {
    os << "period fit " << kModel << " refused: " << f.refusal << '\n';
    return os.str();
  }
  const bool d = f.uncertainty_defined();
  os << "period fit " << kModel << " over " << f.used.size() << " periodic points (" << f.degrees_of_freedom
     << (f.degrees_of_freedom == 1 ? " degree" : " degrees") << " of freedom):\n"
     << "  a = " << with_error(f.a, f.se_a, d) << "   (exponent of k_n)\n"
     << "  b = " << with_error(f.b, f.se_b, d) << "   (exponent of H)\n"
     << "  c = " << with_error(f.c, f.se_c, d) << "   (log c = " << with_error(f.log_c, f.se_log_c, d) << ")\n";
  for (const auto& u : f.unusable) os << "  not used: " << u.label << " (" << u.why << ")\n";
  return os.str();
}

}  // namespace hf::analysis
