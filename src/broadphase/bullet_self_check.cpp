#include "broadphase/bullet_self_check.hpp"

#include <BulletCollision/CollisionShapes/btSphereShape.h>
#include <LinearMath/btTransform.h>

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "broadphase/bullet_convert.hpp"

namespace hf {

void check_bullet_precision() {
  // A radius and centre that float cannot represent: a float build would round them.
  const double r = 0.1234567890123;
  const Vec3 c(1.0 + 1e-12, -2.5, 1e8 + 0.125);
  btSphereShape sphere(r);
  btTransform t;
  t.setIdentity();
  t.setOrigin(to_bt(c));
  btVector3 lo, hi;
  sphere.getAabb(t, lo, hi);
  const Vec3 lo_d = from_bt(lo), hi_d = from_bt(hi);
  const double err = std::max((lo_d - (c - Vec3::Constant(r))).cwiseAbs().maxCoeff(),
                              (hi_d - (c + Vec3::Constant(r))).cwiseAbs().maxCoeff());
  if (!(err < 1e-6) || sizeof(btScalar) != sizeof(double)) {
    std::ostringstream os;
    os << "Bullet self-check failed: the bounding box of a sphere of radius " << r << " came back off by " << err
       << " (btScalar is " << sizeof(btScalar) << " bytes); link Bullet's double build (pkg-config bullet-float64)";
    throw std::runtime_error(os.str());
  }
}

}  // namespace hf
