// PLACEHOLDER: replaced by the owner of 'bench step'.
#include <iostream>
#include "bench/benchmarks.hpp"
int hf::bench::step_main(int, char**) { std::cerr << "hopperflow bench step: not built yet\n"; return 2; }
