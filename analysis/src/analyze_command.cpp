// PLACEHOLDER: replaced by the owner of the 'analyze' subcommand.
#include <iostream>
#include "app/commands.hpp"
int hf::app::analyze_main(int, char**) { std::cerr << "hopperflow analyze: not built yet\n"; return 2; }
