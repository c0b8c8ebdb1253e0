#pragma once

// Performance tables printed by `hopperflow bench ...`; timings are reported, never asserted.
namespace hf::bench {
int broadphase_main(int argc, char** argv);
int step_main(int argc, char** argv);
int stream_main(int argc, char** argv);
}  // namespace hf::bench
