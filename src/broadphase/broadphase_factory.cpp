#include <array>
#include <stdexcept>

#include "broadphase/broadphase.hpp"
#include "broadphase/bullet_brute_force_broadphase.hpp"
#include "broadphase/bullet_dbvt_broadphase.hpp"
#include "broadphase/bullet_sap_broadphase.hpp"
#include "broadphase/cell_list_broadphase.hpp"

namespace hf {

namespace {
constexpr std::array<std::string_view, 4> kStrategies = {"dbvt", "sap", "grid", "brute"};
}

std::span<const std::string_view> broadphase_strategies() { return kStrategies; }

std::unique_ptr<Broadphase> make_broadphase(const BroadphaseOptions& options) {
  if (options.strategy == "dbvt") return std::make_unique<BulletDbvtBroadphase>();
  if (options.strategy == "sap") return std::make_unique<BulletSapBroadphase>(options.world_min, options.world_max);
  if (options.strategy == "grid") return std::make_unique<CellListBroadphase>();
  if (options.strategy == "brute") return std::make_unique<BulletBruteForceBroadphase>();
  throw std::invalid_argument("broadphase.strategy = '" + options.strategy +
                              "': not one of dbvt | sap | grid | brute");
}

}  // namespace hf
