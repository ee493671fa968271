# app: the thin `spaplan` command line (argument parsing and printing; what
# a command does around a planner is in pipeline/). One file per subcommand;
# cli.cpp is the whole CLI as a function (spaplan/app/cli.hpp), installed as
# spaplan::cli so a user's program can be the CLI with its own planners.
add_library(spaplan_app_lib STATIC
  cli.cpp
  common.cpp
  cmd_parse.cpp
  cmd_solve.cpp
  cmd_verify.cpp
  cmd_import.cpp
  cmd_bench.cpp
  cmd_gap.cpp
  cmd_generate.cpp
  cmd_replan.cpp
  cmd_amase.cpp
  cmd_serve.cpp
  cmd_options.cpp
)
add_library(spaplan::cli ALIAS spaplan_app_lib)
target_include_directories(spaplan_app_lib PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
                                                  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                  $<INSTALL_INTERFACE:include>)
target_link_libraries(spaplan_app_lib PUBLIC spaplan::pipeline spaplan::schedule spaplan::interop spaplan::bnb spaplan::formulation spaplan::render spaplan::flight spaplan::replan spaplan::service CLI11::CLI11 fmt::fmt PRIVATE spaplan::bench $<BUILD_INTERFACE:spaplan_warnings>)

add_executable(spaplan main.cpp)
target_link_libraries(spaplan PRIVATE spaplan_app_lib spaplan_warnings)
# `spaplan --version` says the project's version (as spaplan::version() does).
target_compile_definitions(spaplan_app_lib PRIVATE SPAPLAN_VERSION_STRING="${PROJECT_VERSION}")
