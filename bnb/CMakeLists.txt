# bnb: the tree search over partial traces (greedy dive, branch and bound)
# and the planners built on it: greedy, bnb and the paper's Algorithm 1.
spaplan_add_library(bnb
  src/tree_search.cpp
  src/engine_setup.cpp
  src/engine_moves.cpp
  src/engine_joint.cpp
  src/engine_bounds.cpp
  src/engine_chain.cpp
  src/engine_search.cpp
  src/planner_util.cpp
  src/greedy_planner.cpp
  src/bnb_planner.cpp
  src/alg1_planner.cpp
)
target_link_libraries(spaplan_bnb PUBLIC spaplan::schedule PRIVATE spaplan::colgen fmt::fmt)
