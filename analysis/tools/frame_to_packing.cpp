// hopperflow_frame_to_packing: one frame of a run.h5 as a packing file (the layout of fill.h5), so
// that a new run can start from that state with sample.source = PACKING.h5 (positions, velocities
// and spins; the packing holds no contact springs, so they start from zero). Made the demo's start,
// configs/packings/reference_t3.h5 (configs/packings/README.md).
#include <boost/program_options.hpp>
#include <cmath>
#include <filesystem>
#include <iostream>

#include "io/run_file.hpp"
#include "sim/fill_state.hpp"

namespace po = boost::program_options;

int main(int argc, char** argv) {
  std::string run_path, out;
  double time = NAN;
  bool allow_single = false;
  po::options_description opts("usage: hopperflow_frame_to_packing RUN.h5 --time T --out PACKING.h5\n\noptions");
  opts.add_options()("help,h", "show this help")("time", po::value(&time)->required(),
                                                  "time of the frame (time units after the opening; the frame within 1e-9)")(
      "out", po::value(&out)->required(), "packing file to write (refused if it exists)")(
      "allow-float32", po::bool_switch(&allow_single),
      "accept a float32 frame (positions rounded to 6e-8 relative, ~4e-6 D at z = 64: a small perturbation of "
      "the overlaps at the restart, next to the springs that restart from zero anyway)");
  po::options_description all;
  all.add(opts).add_options()("run", po::value(&run_path)->required());
  po::positional_options_description pos;
  pos.add("run", 1);
  try {
    po::variables_map vm;
    po::store(po::command_line_parser(argc, argv).options(all).positional(pos).run(), vm);
    if (vm.count("help")) {
      std::cout << opts << '\n';
      return 0;
    }
    po::notify(vm);
    if (std::filesystem::exists(out)) throw std::runtime_error("--out '" + out + "' exists; not overwritten");
    const hf::RunFileReader run(run_path);
    const auto config = run.config();
    for (const auto& f : run.frames()) {
      if (std::abs(f.time - time) > 1e-9) continue;
      if (f.float_bytes != 8 && !allow_single)
        throw std::runtime_error(run_path + ": the frame at t = " + std::to_string(f.time) +
                                 " is float32, not the exact state (output.precision = float64); --allow-float32 takes it as it is");
      const hf::RunFileReader::Frame frame = run.frame(f.index);
      const double density = std::stod(config.at("sample.density"));
      hf::Particles grains;
      for (std::size_t k = 0; k < frame.id.size(); ++k)
        grains.add(frame.position[k], frame.diameter[k], density, frame.velocity[k], frame.angular_velocity[k]);
      std::map<std::string, std::string> info = {{"origin.run", run_path},
                                                 {"origin.time", std::to_string(f.time)},
                                                 {"origin.precision", f.float_bytes == 8 ? "float64" : "float32"},
                                                 {"origin.version", config.count("version") ? config.at("version") : ""}};
      for (const auto& [k, v] : config) info["origin.config." + k] = v;
      hf::write_packing(out, grains, info, density);
      std::cout << "wrote " << out << ": " << grains.size() << " grains of frame " << f.index << " (t = " << f.time
                << ")\n";
      return 0;
    }
    throw std::runtime_error(run_path + ": no frame at t = " + std::to_string(time));
  } catch (const std::exception& e) {
    std::cerr << "hopperflow_frame_to_packing: " << e.what() << '\n';
    return 2;
  }
}
