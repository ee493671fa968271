# A project outside the spaplan tree, built against the installed package
# (fmt style): tests/package/run_consumer.cmake installs spaplan, then
# configures and builds this with CMAKE_PREFIX_PATH set to the prefix.
cmake_minimum_required(VERSION 3.25)
project(spaplan_consumer LANGUAGES CXX)

find_package(spaplan REQUIRED)

# Load a scenario, solve it with `exact`, verify, print cost, bound and gap.
add_executable(solve_exact solve_exact.cpp)
target_link_libraries(solve_exact PRIVATE spaplan::spaplan)

# The spaplan command line with a planner of its own (`--method mine`).
add_executable(my_spaplan my_spaplan.cpp)
target_link_libraries(my_spaplan PRIVATE spaplan::spaplan spaplan::cli)
