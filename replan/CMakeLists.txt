# replan: planning the rest of a mission from mid-flight (`spaplan replan`):
# vehicle states files, the residual problem after the executed part of a
# plan (docs/semantics.md, "Replanning"), and the merge of its plan with
# the past.
spaplan_add_library(replan
  src/states.cpp
  src/residual.cpp
  src/residual_term.cpp
  src/replan.cpp
)
target_link_libraries(spaplan_replan PUBLIC spaplan::schedule PRIVATE fmt::fmt nlohmann_json::nlohmann_json)
