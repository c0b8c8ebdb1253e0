#include "validate/elastic_gas.hpp"
#include "validate/head_on_impact.hpp"
#include "validate/inclined_plane.hpp"
#include "validate/resting_contact.hpp"
#include "validate/oblique_impact.hpp"
#include "validate/validation_case.hpp"
#include "validate/wall_impact.hpp"

namespace hf::validate {

std::vector<ValidationCase> all_validation_cases() {
  std::vector<ValidationCase> all;
  for (auto family : {head_on_cases, wall_impact_cases, oblique_impact_cases, resting_contact_cases, inclined_plane_cases,
                      elastic_gas_cases, determinism_cases})
    for (auto& c : family()) all.push_back(std::move(c));
  return all;
}

std::vector<ValidationCase> select_cases(const std::string& selector) {
  std::vector<ValidationCase> out;
  for (auto& c : all_validation_cases())
    if (selector.empty() || c.name == selector || c.family == selector) out.push_back(std::move(c));
  return out;
}

}  // namespace hf::validate
