# pipeline: what every command does around a planner: scenario loading, the
# planner registry, termination from limits, solve -> verify -> finish ->
# write. Used by the CLI (app/), bench, serve and the tests.
add_library(spaplan_pipeline
  src/scenario.cpp
  src/registry.cpp
  src/pipeline.cpp
)
add_library(spaplan::pipeline ALIAS spaplan_pipeline)
target_include_directories(spaplan_pipeline PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(spaplan_pipeline
  PUBLIC spaplan::schedule spaplan::mission
  PRIVATE spaplan::bnb spaplan::formulation spaplan::interop spaplan::render spaplan_warnings fmt::fmt)
