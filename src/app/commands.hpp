#pragma once

// The subcommands of `hopperflow`; each parses its own options (and --help).
namespace hf::app {
int run_main(int argc, char** argv);
int validate_main(int argc, char** argv);
int bench_main(int argc, char** argv);
int analyze_main(int argc, char** argv);
int sweep_main(int argc, char** argv);
int study_main(int argc, char** argv);
}  // namespace hf::app
