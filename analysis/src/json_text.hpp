#pragma once
// JSON text of strings and numbers, for the analysis' summary.json and the study's period_fit.json.
#include <string>

namespace hf::analysis {

std::string json_string(const std::string& s);  // quoted, with JSON's escapes
// NaN and infinities as null (JSON has no such numbers); `digits` significant digits.
std::string json_number(double v, int digits = 12);

}  // namespace hf::analysis
