# schedule: binding a term to a mission, timing of a plan, costs, plan
# files, the verifier, the planner contract and the exhaustive reference
# solver (enumerate).
add_library(spaplan_schedule
  src/problem.cpp
  src/structure.cpp
  src/assignment_order.cpp
  src/plan_io.cpp
  src/timing.cpp
  src/timing_graph.cpp
  src/waypoints.cpp
  src/verify.cpp
  src/planner.cpp
  src/options.cpp
  src/stats.cpp
  src/enumerate.cpp
)
add_library(spaplan::schedule ALIAS spaplan_schedule)
target_include_directories(spaplan_schedule PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(spaplan_schedule PUBLIC spaplan::spec spaplan::mission nlohmann_json::nlohmann_json PRIVATE spaplan_warnings fmt::fmt)
