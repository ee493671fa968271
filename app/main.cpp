// spaplan: the command line (app/cli.cpp; each subcommand is in cmd_*.cpp).
#include "spaplan/app/cli.hpp"

int main(int argc, char** argv) { return spaplan::app::run_cli(argc, argv); }
