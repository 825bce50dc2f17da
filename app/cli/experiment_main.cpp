// foonkb-experiment: the experiment command in its own executable, which foonkb runs (see command.h).
#include "app/cli/command_line.h"

int main(int argc, char** argv) { return foonkb::cli::run_command_line(argc, argv, foonkb::cli::add_experiment_command); }
