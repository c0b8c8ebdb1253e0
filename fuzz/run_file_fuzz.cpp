// What `hopperflow analyze` reads of a run.h5, on arbitrary bytes: RunFile (/config, /grains,
// /frames), the discharge record, every frame, the hopper from /config and the in-situ record
// /eulerian with the default settings, as analyze_run does before its passes. FileError (HDF5's
// own failures included) and std::invalid_argument (a /config value or record the analysis
// refuses) are the documented refusals.
#include <stdexcept>

#include "analysis_settings.hpp"
#include "eulerian_record.hpp"
#include "fuzz_input.hpp"
#include "hopper_geometry.hpp"
#include "run_file.hpp"

namespace an = hf::analysis;

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // HDF5 would print its error stack on every refusal
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const an::RunFile run(hf::fuzz::write_input("run.h5", data, size));
    run.discharge();
    for (std::size_t i = 0; i < run.frames().size(); ++i) run.read_frame(i);
    const an::HopperGeometry hopper = an::HopperGeometry::from_config(run.config());
    if (an::has_eulerian_record(run))
      an::read_eulerian_record(run, hopper, run.config_real("output.window_start"),
                               run.config_real("output.window_end"), an::AnalysisSettings{});
  } catch (const an::FileError&) {
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
