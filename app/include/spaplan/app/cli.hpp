// The `spaplan` command line as a function, so that a program of your own
// can be the CLI with your planners in it (docs/api.md, "Your own
// planner"): register them (spaplan::register_planner, register_heuristic),
// then `return spaplan::app::run_cli(argc, argv);`. Every list the CLI
// shows (solve --method, bench's methods, `spaplan options`, --help) is read
// from the registry when run_cli runs. Linked as spaplan::cli.
#pragma once

namespace spaplan::app {

// Parses the arguments, runs the subcommand and returns the exit code
// (README.md, "Exit codes"). Errors are printed to stderr, never thrown.
int run_cli(int argc, char** argv);

}  // namespace spaplan::app
