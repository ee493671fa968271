# schedule: binding a term to a mission, timing of a plan, costs, plan
# files, the verifier, the planner contract and the exhaustive reference
# solver (enumerate).
spaplan_add_library(schedule
  src/problem.cpp
  src/structure.cpp
  src/assignment_order.cpp
  src/plan_io.cpp
  src/timing.cpp
  src/timing_graph.cpp
  src/waypoints.cpp
  src/verify.cpp
  src/planner.cpp
  src/enumerate.cpp
)
target_link_libraries(spaplan_schedule PUBLIC spaplan::spec spaplan::mission nlohmann_json::nlohmann_json PRIVATE fmt::fmt)
