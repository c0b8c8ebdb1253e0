#include <array>
#include <stdexcept>

#include "broadphase/broadphase.hpp"
#include "broadphase/bullet_dbvt_broadphase.hpp"

namespace hf {

namespace {
constexpr std::array<std::string_view, 1> kStrategies = {"dbvt"};
}

std::span<const std::string_view> broadphase_strategies() { return kStrategies; }

std::unique_ptr<Broadphase> make_broadphase(const BroadphaseOptions& options) {
  if (options.strategy == "dbvt") return std::make_unique<BulletDbvtBroadphase>();
  throw std::invalid_argument("broadphase.strategy = '" + options.strategy + "': not one of the built strategies");
}

}  // namespace hf
