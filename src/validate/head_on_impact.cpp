#include "validate/head_on_impact.hpp"

#include <cstdio>

#include "validate/normal_impact.hpp"

namespace hf::validate {

std::string gamma_label(double gamma) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "g%.1f", gamma);
  return buf;
}

std::vector<ValidationCase> head_on_cases() {
  std::vector<ValidationCase> cases;
  for (double gamma : kImpactDampingRatios) {
    cases.push_back({"head_on_equal_" + gamma_label(gamma), "head_on", [gamma](Effort) {
                       NormalImpactSpec s;
                       s.damping_ratio = gamma;
                       return normal_impact_rows("head_on_equal_" + gamma_label(gamma), s);
                     }});
  }
  for (double gamma : kImpactDampingRatios) {
    cases.push_back({"head_on_unequal_" + gamma_label(gamma), "head_on", [gamma](Effort) {
                       NormalImpactSpec s;
                       s.second_diameter = 2;
                       s.damping_ratio = gamma;
                       return normal_impact_rows("head_on_unequal_" + gamma_label(gamma), s);
                     }});
  }
  return cases;
}

}  // namespace hf::validate
