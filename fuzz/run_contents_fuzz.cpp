// The whole of `hopperflow analyze` on run files that are sound HDF5 with arbitrary contents:
// the bytes choose a /config (hopper, window, interval: numbers in and out of range, NaN, Inf or
// text), grains, frames (times in and out of order, ids missing, repeated or beyond /grains,
// positions and velocities anywhere), a discharge record and, or not, an in-situ record (/eulerian,
// through the run's own SeriesGroup and layout: rows on or off the time grid, values odd or not,
// an axis that is not the one its settings give). SyntheticRunWriter writes them by the contract,
// and analyze_run runs every pass on them with a coarse grid; then the summary
// and the findings table are written. run_file's raw-byte mutations mostly break the HDF5
// structure and stop in HDF5 or at a checksum; this target reaches the analysis' own checks
// and arithmetic. FileError and std::invalid_argument are the documented refusals.
#include <fuzzer/FuzzedDataProvider.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "analysis_output.hpp"
#include "analyzer.hpp"
#include "eulerian_layout.hpp"
#include "core/log.hpp"
#include "findings_table.hpp"
#include "io/io_error.hpp"
#include "fuzz_input.hpp"
#include "synthetic_run.hpp"

namespace an = hf::analysis;

namespace {

// Mostly a value in [lo, hi]; now and then NaN, an infinity or any double.
double pick(FuzzedDataProvider& in, double lo, double hi) {
  switch (in.ConsumeIntegralInRange<int>(0, 31)) {
    case 28: return std::numeric_limits<double>::quiet_NaN();
    case 29: return std::numeric_limits<double>::infinity();
    case 30: return -std::numeric_limits<double>::infinity();
    case 31: return in.ConsumeFloatingPoint<double>();
    default: return in.ConsumeFloatingPointInRange<double>(lo, hi);
  }
}

// A config value as the writer of run.h5 prints numbers, or text, or nothing at all.
void put(FuzzedDataProvider& in, std::map<std::string, std::string>& config, const std::string& key, double lo,
         double hi) {
  switch (in.ConsumeIntegralInRange<int>(0, 15)) {
    case 14: config.erase(key); return;
    case 15: config[key] = in.ConsumeRandomLengthString(12); return;
    default: {
      char b[40];
      std::snprintf(b, sizeof b, "%.17g", pick(in, lo, hi));
      config[key] = b;
    }
  }
}

// A value of the in-situ record's field `name` at height z, time t, from the flow.
double field_value(const std::string& name, const an::PeriodicFlow& flow, double z, double t) {
  if (name.ends_with("/speed")) return flow.speed(z, t);
  if (name.ends_with("/vertical_velocity")) return -flow.speed(z, t);
  if (name.ends_with("/coordination")) return flow.coordination(z, t);
  if (name.ends_with("/solid_fraction")) return 0.6;
  return 0;  // radial velocity
}

// The in-situ record as the run writes it, sampled with `settings` so that the analysis takes it,
// from a top the sampler can choose; odd rows, values, axis top or sampling attribute as the
// input puts them.
void write_eulerian(FuzzedDataProvider& in, const an::SyntheticRunWriter& w, const std::string& path,
                    const an::HopperGeometry& hopper, const an::AnalysisSettings& settings, double t0,
                    double interval, const an::PeriodicFlow& flow) {
  const an::EulerianPoints points(hopper, settings, in.ConsumeFloatingPointInRange<double>(0, hopper.height));
  hf::SeriesLayout layout = an::eulerian_layout(points, settings);
  std::vector<double>& axis_z = layout.constants["axis_z"];
  if (in.ConsumeIntegralInRange<int>(0, 7) == 7 && !axis_z.empty()) axis_z.back() = pick(in, -50, 50);
  if (in.ConsumeIntegralInRange<int>(0, 15) == 15) layout.attributes["half_planes"] = std::to_string(in.ConsumeIntegral<int>());
  hf::SeriesGroup record = hf::SeriesGroup::create(w.file(), layout, path);
  std::vector<std::vector<float>> values(layout.fields.size());
  std::vector<const float*> rows(layout.fields.size());
  for (int r = in.ConsumeIntegralInRange<int>(0, 24), k = 0; k < r; ++k) {
    const double time = in.ConsumeIntegralInRange<int>(0, 15) == 15 ? pick(in, -1, 5) : t0 + k * interval;
    for (std::size_t f = 0; f < layout.fields.size(); ++f) {
      const auto& [name, shape] = layout.fields[f];
      std::vector<float>& v = values[f];
      if (shape.empty()) {
        v.assign(1, static_cast<float>(hopper.height));  // the free surface
      } else if (shape.size() == 1) {
        v.resize(shape[0]);
        for (std::size_t i = 0; i < v.size(); ++i) v[i] = static_cast<float>(field_value(name, flow, points.axis_z[i], time));
      } else {
        v.resize(shape[0] * shape[1]);
        for (std::size_t i = 0; i < v.size(); ++i)
          v[i] = static_cast<float>(field_value(name, flow, points.grid.z[i % shape[1]], time));
      }
      for (int odd = std::max(0, in.ConsumeIntegralInRange<int>(-24, 2)); odd > 0 && !v.empty(); --odd)
        v[in.ConsumeIntegralInRange<std::size_t>(0, v.size() - 1)] = static_cast<float>(pick(in, -50, 50));
      rows[f] = v.data();
    }
    record.append(time, rows);
  }
}

void write_run(FuzzedDataProvider& in, const std::string& path, const an::AnalysisSettings& settings) {
  an::HopperGeometry hopper;
  hopper.outlet_diameter = in.ConsumeFloatingPointInRange<double>(2, 12);
  hopper.angle_deg = in.ConsumeFloatingPointInRange<double>(45, 90);
  hopper.height = in.ConsumeFloatingPointInRange<double>(4, 30);
  const double t0 = in.ConsumeFloatingPointInRange<double>(0, 2);
  const double interval = in.ConsumeFloatingPointInRange<double>(0.002, 0.1);
  const int frames = in.ConsumeIntegralInRange<int>(0, 16);
  auto config = an::synthetic_config(hopper, t0, t0 + (frames - 1) * interval, interval);
  const an::HopperGeometry recorded = an::HopperGeometry::from_config(config);  // as the analysis will read it
  if (in.ConsumeBool()) {
    put(in, config, "hopper.outlet_diameter", 0, 20);
    put(in, config, "hopper.angle", 0, 120);
    put(in, config, "hopper.height", -5, 40);
    put(in, config, "output.window_start", -1, 3);
    put(in, config, "output.window_end", -1, 3);
    put(in, config, "output.interval", -0.01, 0.2);
  }
  const std::size_t grains = in.ConsumeIntegralInRange<std::size_t>(0, 200);
  std::vector<double> diameter(grains);
  for (double& d : diameter) d = in.ConsumeBool() ? 1.0 : pick(in, 0.2, 3);
  an::SyntheticRunWriter::Options options;
  options.single_precision = in.ConsumeBool();
  options.fixed_length_strings = in.ConsumeBool();
  options.angular_velocity = in.ConsumeBool();
  an::SyntheticRunWriter w(path, config, diameter, options);

  an::DischargeRecord d;
  const int records = in.ConsumeIntegralInRange<int>(0, 60);
  for (int k = 0; k < records; ++k) {
    d.time.push_back(in.ConsumeIntegralInRange<int>(0, 7) == 7 ? pick(in, -1, 5) : 0.05 * k);
    d.mass_passed.push_back(pick(in, 0, 1000));
    d.grains_passed.push_back(pick(in, 0, 1000));
  }
  if (in.ConsumeIntegralInRange<int>(0, 7) == 7 && !d.time.empty()) d.mass_passed.pop_back();  // lengths that disagree
  w.write_discharge(d);

  // Grains at sites inside the hopper (a byte per coordinate), a flow whose speed and
  // coordination oscillate with a period of the input's choosing, so that the period search
  // has something to find; odd values (NaN, far away, an id repeated or beyond /grains) go
  // where the input puts them.
  const double r_top = hopper.wall_radius(hopper.height);
  auto unit = [&in] { return in.ConsumeIntegral<std::uint8_t>() / 255.0; };
  std::vector<double> site(3 * grains);
  for (std::size_t g = 0; g < grains; ++g) {
    site[3 * g] = (2 * unit() - 1) * r_top;
    site[3 * g + 1] = (2 * unit() - 1) * r_top;
    site[3 * g + 2] = unit() * (hopper.height + 2) - 1;
  }
  an::PeriodicFlow flow;
  flow.period = in.ConsumeFloatingPointInRange<double>(0.005, 1);
  flow.wave_speed = in.ConsumeFloatingPointInRange<double>(-100, 100);
  flow.speed_amplitude = in.ConsumeFloatingPointInRange<double>(0, 1);
  flow.coordination_mean = 4.5;
  flow.coordination_amplitude = 2 * flow.speed_amplitude;
  for (int f = 0; f < frames; ++f) {
    const double time = in.ConsumeIntegralInRange<int>(0, 15) == 15 ? pick(in, -1, 5) : t0 + f * interval;
    std::vector<std::uint32_t> id(grains);
    std::vector<double> position(site), velocity(3 * grains, 0.0);
    std::vector<std::uint16_t> coordination(grains);
    for (std::size_t g = 0; g < grains; ++g) {
      id[g] = static_cast<std::uint32_t>(g);
      velocity[3 * g + 2] = -flow.speed(site[3 * g + 2], time);
      position[3 * g + 2] += velocity[3 * g + 2] * (time - t0);
      // Not dithered_coordination: at a NaN time c is NaN, which it would cast.
      const double c = flow.coordination(site[3 * g + 2], time);
      coordination[g] = c >= 0 && c < 12 ? static_cast<std::uint16_t>(c) : 0;
    }
    // Most frames clean, some with one to three odd values.
    for (int odd = std::max(0, in.ConsumeIntegralInRange<int>(-12, 3)); odd > 0 && grains > 0; --odd) {
      const std::size_t g = in.ConsumeIntegralInRange<std::size_t>(0, grains - 1);
      switch (in.ConsumeIntegralInRange<int>(0, 4)) {
        case 0: id[g] = in.ConsumeIntegralInRange<std::uint32_t>(0, static_cast<std::uint32_t>(grains) + 2); break;
        case 1: position[3 * g + in.ConsumeIntegralInRange<int>(0, 2)] = pick(in, -50, 50); break;
        case 2: velocity[3 * g + in.ConsumeIntegralInRange<int>(0, 2)] = pick(in, -50, 50); break;
        case 3: coordination[g] = in.ConsumeIntegral<std::uint16_t>(); break;
        default:  // a grain left out of this frame
          id.erase(id.begin() + g);
          position.erase(position.begin() + 3 * g, position.begin() + 3 * g + 3);
          velocity.erase(velocity.begin() + 3 * g, velocity.begin() + 3 * g + 3);
          coordination.erase(coordination.begin() + g);
          odd = 1;  // the sizes changed: nothing more in this frame
      }
    }
    w.write_frame(time, id, position, velocity, coordination);
  }
  if (in.ConsumeBool()) write_eulerian(in, w, path, recorded, settings, t0, interval, flow);
}

// HOPPERFLOW_FUZZ_SHOW_REFUSALS=1: how far each input got ("analysed", or the refusal) on
// stderr, to see how deep inputs go.
void show(const std::string& outcome) {
  static const bool on = std::getenv("HOPPERFLOW_FUZZ_SHOW_REFUSALS") != nullptr;
  if (on) std::fprintf(stderr, "%s\n", outcome.c_str());
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // HDF5 would print its error stack on every refusal
  hf::set_log_sink([](hf::LogLevel, const std::string&) {});  // the analysis' warnings, on most inputs
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider in(data, size);
  const std::string run = hf::fuzz::scratch_dir() + "/run.h5";
  std::remove(run.c_str());
  an::AnalysisSettings s;
  // Coarse, so that an input takes tens of milliseconds under the sanitizers: every pass still runs.
  s.half_planes = 2;
  s.grid_points = 12;
  s.axis_spacing = 1;
  s.threads = 1;
  s.stack_periods = 2;
  s.probe_z = in.ConsumeIntegralInRange<int>(0, 7) == 7 ? pick(in, -2, 40) : in.ConsumeFloatingPointInRange<double>(0.5, 20);
  if (in.ConsumeBool()) s.probe_below_surface = in.ConsumeFloatingPointInRange<double>(0, 12);
  const char* sources[] = {"auto", "frames", "eulerian"};
  s.source = sources[in.ConsumeIntegralInRange<int>(0, 2)];
  try {
    write_run(in, run, s);
  } catch (const an::FileError& e) {  // a file the writer could not make (not what is under test)
    show(std::string("not written: ") + e.what());
    return 0;
  } catch (const hf::IoError& e) {
    show(std::string("not written: ") + e.what());
    return 0;
  }
  try {
    const an::AnalysisResult result = an::analyze_run(run, s);
    an::write_summary_json(result, hf::fuzz::scratch_dir() + "/summary.json");
    (void)an::findings_table(result);
    show("analysed");
  } catch (const an::FileError& e) {
    show(std::string("refused: ") + e.what());
  } catch (const std::invalid_argument& e) {
    show(std::string("refused: ") + e.what());
  }
  return 0;
}
