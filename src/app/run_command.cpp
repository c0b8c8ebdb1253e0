// PLACEHOLDER: replaced by the owner of the 'run' subcommand.
#include <iostream>
#include "app/commands.hpp"
int hf::app::run_main(int, char**) { std::cerr << "hopperflow run: not built yet\n"; return 2; }
