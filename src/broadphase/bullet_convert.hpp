#pragma once
#include <LinearMath/btVector3.h>

#include "core/vec3.hpp"

// The whole project links Bullet's double build; mixing in the float build
// compiles and links but returns garbage boxes (DESIGN.md, STYLE.md).
#ifndef BT_USE_DOUBLE_PRECISION
#error "hopperflow must be built against Bullet's double build (pkg-config bullet-float64)"
#endif

namespace hf {
inline btVector3 to_bt(const Vec3& v) { return btVector3(v.x(), v.y(), v.z()); }
inline Vec3 from_bt(const btVector3& v) { return Vec3(v.x(), v.y(), v.z()); }
}  // namespace hf
