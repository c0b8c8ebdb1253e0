#include "validate/wall_impact.hpp"

#include "validate/head_on_impact.hpp"
#include "validate/normal_impact.hpp"

namespace hf::validate {

std::vector<ValidationCase> wall_impact_cases() {
  std::vector<ValidationCase> cases;
  for (double gamma : kImpactDampingRatios) {
    const std::string name = "wall_normal_" + gamma_label(gamma);
    cases.push_back({name, "wall_normal", [gamma, name](Effort) {
                       NormalImpactSpec s;
                       s.second_diameter = 0;
                       s.damping_ratio = gamma;
                       return normal_impact_rows(name, s);
                     }});
  }
  return cases;
}

}  // namespace hf::validate
