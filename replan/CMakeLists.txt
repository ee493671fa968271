# replan: planning the rest of a mission from mid-flight (`spaplan replan`):
# vehicle states files, the residual problem after the executed part of a
# plan (docs/semantics.md, "Replanning"), and the merge of its plan with
# the past.
add_library(spaplan_replan
  src/states.cpp
  src/residual.cpp
  src/residual_term.cpp
  src/replan.cpp
)
add_library(spaplan::replan ALIAS spaplan_replan)
target_include_directories(spaplan_replan PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(spaplan_replan PUBLIC spaplan::schedule PRIVATE spaplan_warnings fmt::fmt nlohmann_json::nlohmann_json)
