#pragma once
#include <functional>
#include <string>
#include <vector>

namespace hf::validate {

// One checked quantity of one case: what the engine gave, what the law must
// give, and whether |measured - exact| / scale stays within tolerance.
struct ValidationRow {
  std::string case_name;
  std::string quantity;
  double measured = 0;
  double exact = 0;
  double rel_error = 0;
  double tolerance = 0;
  bool pass = false;
};

// rel_error = |measured - exact| / scale; scale defaults to |exact| (give it
// explicitly when the exact value is 0, e.g. a momentum drift or a violation).
ValidationRow make_row(std::string case_name, std::string quantity, double measured, double exact,
                       double tolerance, double scale = 0);

// How hard a case works: the command runs the full length; GoogleTests may
// run a shorter version with a tolerance derived for that length.
enum class Effort { Test, Full };

struct ValidationCase {
  std::string name;    // e.g. head_on_equal_g0.2
  std::string family;  // e.g. head_on
  std::function<std::vector<ValidationRow>(Effort)> run;
};

// Every case of the suite, in the order the command prints them.
std::vector<ValidationCase> all_validation_cases();

// Cases whose name or family equals `selector` (all when it is empty).
std::vector<ValidationCase> select_cases(const std::string& selector);

}  // namespace hf::validate
