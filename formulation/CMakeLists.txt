# formulation: the exact methods on top of the solver layer. The MILP of a
# whole problem (`--method milp`), the loiter-and-speed NLP that refines a
# fixed assignment (`--refine`), and `--method exact`, which chains the tree
# search, the MILP and the refinement.
spaplan_add_library(formulation
  src/timing_rows.cpp
  src/milp.cpp
  src/milp_constraints.cpp
  src/refine.cpp
  src/refine_plan.cpp
  src/cg_stage.cpp
  src/lns_stage.cpp
  src/planners.cpp
)
# The tree search supplies the incumbents.
target_link_libraries(spaplan_formulation PUBLIC spaplan::schedule PRIVATE spaplan::bnb spaplan::colgen spaplan::lns spaplan::solvers fmt::fmt)
