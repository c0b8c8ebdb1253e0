// PLACEHOLDER: replaced by the owner of the 'sweep' subcommand.
#include <iostream>
#include "app/commands.hpp"
int hf::app::sweep_main(int, char**) { std::cerr << "hopperflow sweep: not built yet\n"; return 2; }
