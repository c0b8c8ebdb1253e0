#include <iostream>
#include <string_view>

#include "app/commands.hpp"
#include "bench/benchmarks.hpp"

int hf::app::bench_main(int argc, char** argv) {
  const std::string_view what = argc >= 2 ? argv[1] : "";
  if (what == "broadphase") return hf::bench::broadphase_main(argc - 1, argv + 1);
  if (what == "step") return hf::bench::step_main(argc - 1, argv + 1);
  if (what == "stream") return hf::bench::stream_main(argc - 1, argv + 1);
  std::ostream& os = (what == "--help" || what == "-h") ? std::cout : std::cerr;
  os << "usage: hopperflow bench broadphase|step|stream [options]   (--help on each)\n"
        "  broadphase  build/update time, pairs and memory of each broadphase strategy\n"
        "  step        grain-steps per second of the full step on a settled 50,000-grain hopper, or on N generated\n"
        "              grains (--grains N), with peak RSS per grain and bytes per grain-step\n"
        "  stream      memory bandwidth of STREAM's triad (the bound of the step's bytes per grain-step)\n";
  return (what == "--help" || what == "-h") ? 0 : 2;
}
