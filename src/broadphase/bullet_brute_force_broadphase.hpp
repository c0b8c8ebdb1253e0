#pragma once
#include <memory>
#include <vector>

#include "broadphase/broadphase.hpp"

class btSimpleBroadphase;
struct btBroadphaseProxy;

namespace hf {

// Bullet's btSimpleBroadphase: every box against every other, O(N^2) per
// call. For small samples and as the reference answer. Proxies persist between
// calls, keyed by grain id, like the DBVT strategy's; the handle pool is fixed
// at construction, so it is rebuilt (twice the size) when more grains appear.
class BulletBruteForceBroadphase final : public Broadphase {
 public:
  BulletBruteForceBroadphase();
  ~BulletBruteForceBroadphase() override;
  std::string_view name() const override { return "brute"; }
  void find_pairs(const GrainBounds& grains, std::vector<CandidatePair>& out) override;
  std::size_t memory_bytes() const override;

 private:
  void reset(std::size_t capacity);

  std::unique_ptr<btSimpleBroadphase> broadphase_;
  std::size_t capacity_ = 0;
  std::size_t live_ = 0;
  std::vector<btBroadphaseProxy*> proxy_of_id_;
  std::vector<std::uint32_t> slot_of_id_;
};

}  // namespace hf
