# pipeline: what every command does around a planner: scenario loading, the
# planner registry, termination from limits, solve -> verify -> finish ->
# write. Used by the CLI (app/), bench, serve and the tests.
spaplan_add_library(pipeline
  src/scenario.cpp
  src/registry.cpp
  src/pipeline.cpp
)
target_link_libraries(spaplan_pipeline
  PUBLIC spaplan::schedule spaplan::mission
  PRIVATE spaplan::bnb spaplan::lns spaplan::formulation spaplan::interop spaplan::render fmt::fmt)
