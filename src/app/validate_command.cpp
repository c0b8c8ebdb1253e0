// PLACEHOLDER: replaced by the owner of the 'validate' subcommand.
#include <iostream>
#include "app/commands.hpp"
int hf::app::validate_main(int, char**) { std::cerr << "hopperflow validate: not built yet\n"; return 2; }
