// PLACEHOLDER: replaced by the owner of 'bench broadphase'.
#include <iostream>
#include "bench/benchmarks.hpp"
int hf::bench::broadphase_main(int, char**) { std::cerr << "hopperflow bench broadphase: not built yet\n"; return 2; }
