#include "in_situ_sampler.hpp"

#include <omp.h>

#include <limits>
#include <optional>

#include "eulerian_layout.hpp"
#include "eulerian_points.hpp"
#include "hopper_geometry.hpp"
#include "io/io_error.hpp"

namespace hf::analysis {
namespace {

// The grains as `hopperflow analyze` reads them from a frame: rows in id order, positions and
// velocities rounded to output.precision, volume from the diameter as the reader computes it.
void frame_of(const Particles& g, const std::vector<std::uint16_t>& coordination, bool single, double time,
              Frame& f) {
  std::vector<std::size_t> order(g.next_id, std::numeric_limits<std::size_t>::max());
  for (std::size_t i = 0; i < g.size(); ++i) order[g.id[i]] = i;
  f.time = time;
  f.resize(g.size());
  auto round = [single](double v) { return single ? static_cast<double>(static_cast<float>(v)) : v; };
  std::size_t r = 0;
  for (std::size_t slot : order) {
    if (slot == std::numeric_limits<std::size_t>::max()) continue;
    f.id[r] = g.id[slot];
    f.x[r] = round(g.position[slot].x());
    f.y[r] = round(g.position[slot].y());
    f.z[r] = round(g.position[slot].z());
    f.vx[r] = round(g.velocity[slot].x());
    f.vy[r] = round(g.velocity[slot].y());
    f.vz[r] = round(g.velocity[slot].z());
    f.coordination[r] = coordination.size() == g.size() ? coordination[slot] : 0.0;
    f.volume[r] = grain_volume(2.0 * g.radius[slot]);
    ++r;
  }
}

class InSituSampler final : public ScheduledObserver<WindowSchedule> {
 public:
  explicit InSituSampler(const ObserverContext& ctx)
      : ScheduledObserver(ctx.window),
        writer_(ctx.writer),
        dt_(ctx.dt),
        single_(ctx.config.str("output.precision") == "float32"),
        hopper_(HopperGeometry::from_config(ctx.config.values())),
        settings_(in_situ_settings()),
        sampler_(settings_.sampler) {
    // A resumed run keeps the axis of its first sample (the free surface then set its top).
    if (ctx.resumed && writer_.has_series(kEulerianGroup)) {
      const std::vector<double> axis_z = writer_.series_constant(kEulerianGroup, "axis_z");
      if (axis_z.empty()) throw IoError(writer_.path() + ": /eulerian/axis_z holds no point: the record is damaged");
      points_.emplace(hopper_, settings_, axis_z.back());
    }
  }
  void observe(std::uint64_t step, const Simulation& sim) override {
    frame_of(sim.grains(), sim.coordination(), single_, static_cast<double>(step) * dt_, frame_);
    if (!points_) points_.emplace(hopper_, settings_, axis_top(frame_, hopper_, settings_));
    if (!writer_.has_series(kEulerianGroup)) writer_.create_series(eulerian_layout(*points_, settings_));
    sample_frame(sampler_, frame_, *points_, settings_, fields_);
    std::vector<const float*> rows{&fields_.surface};
    for (const auto& a : fields_.axis) rows.push_back(a.data());
    for (const auto& p : fields_.plane) rows.push_back(p.data());
    writer_.append_series(kEulerianGroup, fields_.time, rows);
  }

 private:
  RunFileWriter& writer_;
  double dt_;
  bool single_;
  HopperGeometry hopper_;
  AnalysisSettings settings_;
  EulerianSampler sampler_;
  std::optional<EulerianPoints> points_;
  Frame frame_;
  FrameFields fields_;
};

}  // namespace

AnalysisSettings in_situ_settings() { return AnalysisSettings{}; }

std::unique_ptr<DischargeObserver> make_in_situ_sampler(const ObserverContext& ctx) {
  if (ctx.config.str("output.eulerian") != "on") return nullptr;
  return std::make_unique<InSituSampler>(ctx);
}

}  // namespace hf::analysis
