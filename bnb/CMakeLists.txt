# bnb: the tree search over partial traces (greedy dive, branch and bound)
# and the planners built on it: greedy, bnb and the paper's Algorithm 1.
add_library(spaplan_bnb
  src/tree_search.cpp
  src/engine_setup.cpp
  src/engine_moves.cpp
  src/engine_bounds.cpp
  src/engine_search.cpp
  src/planner_util.cpp
  src/greedy_planner.cpp
  src/bnb_planner.cpp
  src/alg1_planner.cpp
)
add_library(spaplan::bnb ALIAS spaplan_bnb)
target_include_directories(spaplan_bnb PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(spaplan_bnb PUBLIC spaplan::schedule PRIVATE spaplan_warnings fmt::fmt)
