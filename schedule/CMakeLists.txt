# schedule: binding a term to a mission, the term-structure module, timing
# of a plan, costs, plan files, the verifier, the planner contract and the
# exhaustive reference solver (enumerate).
#
# Everything but the term-structure module is one object library, so that
# tests/schedule can link the same objects (the verifier among them) with a
# deliberately broken structure module (spaplan_schedule_with_structure).
add_library(spaplan_schedule_objects OBJECT
  src/problem.cpp
  src/assignment_order.cpp
  src/plan_io.cpp
  src/timing.cpp
  src/timing_graph.cpp
  src/waypoints.cpp
  src/verify.cpp
  src/verify_term.cpp
  src/planner.cpp
  src/options.cpp
  src/stats.cpp
  src/enumerate.cpp
)
target_include_directories(spaplan_schedule_objects PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(spaplan_schedule_objects PUBLIC spaplan::spec spaplan::mission nlohmann_json::nlohmann_json PRIVATE $<BUILD_INTERFACE:spaplan_warnings> fmt::fmt)

# spaplan_schedule_with_structure(NAME [MUTANT n]): the schedule library
# with the structure module built as given (MUTANT 0, the default, is the
# real one; see src/structure.cpp for the others, which only tests build).
function(spaplan_schedule_with_structure name)
  cmake_parse_arguments(S "" "MUTANT" "" ${ARGN})
  add_library(${name} $<TARGET_OBJECTS:spaplan_schedule_objects> ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/src/structure.cpp)
  if(S_MUTANT)
    target_compile_definitions(${name} PRIVATE SPAPLAN_STRUCTURE_MUTANT=${S_MUTANT})
  endif()
  target_include_directories(${name} PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_FUNCTION_LIST_DIR}/include> $<INSTALL_INTERFACE:include>)
  target_link_libraries(${name} PUBLIC spaplan::spec spaplan::mission nlohmann_json::nlohmann_json PRIVATE $<BUILD_INTERFACE:spaplan_warnings> fmt::fmt)
endfunction()

spaplan_schedule_with_structure(spaplan_schedule)
add_library(spaplan::schedule ALIAS spaplan_schedule)
