# formulation: the exact methods on top of the solver layer. The MILP of a
# whole problem (`--method milp`), the loiter-and-speed NLP that refines a
# fixed assignment (`--refine`), and `--method exact`, which chains the tree
# search, the MILP and the refinement.
add_library(spaplan_formulation
  src/timing_rows.cpp
  src/milp.cpp
  src/milp_constraints.cpp
  src/refine.cpp
  src/refine_plan.cpp
  src/planners.cpp
)
add_library(spaplan::formulation ALIAS spaplan_formulation)
target_include_directories(spaplan_formulation PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
# The tree search supplies the incumbents.
target_link_libraries(spaplan_formulation PUBLIC spaplan::schedule PRIVATE spaplan::bnb spaplan::solvers spaplan_warnings fmt::fmt)
