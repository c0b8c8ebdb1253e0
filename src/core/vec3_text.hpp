#pragma once
#include <string>

#include "core/number_text.hpp"
#include "core/vec3.hpp"

namespace hf {

// A position or velocity as messages print it: "(x, y, z)", each as fmt() prints a number.
inline std::string fmt(const Vec3& v) { return "(" + fmt(v.x()) + ", " + fmt(v.y()) + ", " + fmt(v.z()) + ")"; }

}  // namespace hf
