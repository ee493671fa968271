# Reliability: hostile inputs, fuzz regressions, limits, Ctrl-C and "nothing
# lost" (docs/reliability.md).
set(BAD ${PROJECT_SOURCE_DIR}/tests/bad-inputs)
set(GEN ${CMAKE_CURRENT_BINARY_DIR})  # generated/ inputs live here
set(RWORK ${CMAKE_CURRENT_BINARY_DIR}/work)
file(MAKE_DIRECTORY ${RWORK})

# --- replay of the fuzz regression corpus through the fuzz entry points
spaplan_add_test(test_reliability
  SOURCES test_fuzz_regressions.cpp ${PROJECT_SOURCE_DIR}/fuzz/entry_points.cpp
  LIBS spaplan::schedule spaplan::mission spaplan::spec fmt::fmt)
target_include_directories(test_reliability PRIVATE ${PROJECT_SOURCE_DIR}/fuzz)
target_compile_definitions(test_reliability PRIVATE
  SPAPLAN_FUZZ_PLAN_SCENARIO="${PROJECT_SOURCE_DIR}/fuzz/plan-scenario.json")
if(TARGET spaplan_interop AND EXISTS ${PROJECT_SOURCE_DIR}/interop/include/spaplan/interop/uxas.hpp)
  target_compile_definitions(test_reliability PRIVATE SPAPLAN_FUZZ_HAVE_UXAS=1)
  target_link_libraries(test_reliability PRIVATE spaplan::interop)
endif()

# --- every planner under a stop condition that has already fired
spaplan_add_test(test_planner_limits SOURCES test_planner_limits.cpp LIBS spaplan::pipeline spaplan::bench)

# --- solver faults: failures and early stops are reported, with a fallback
spaplan_add_test(test_solver_faults SOURCES test_solver_faults.cpp LIBS spaplan::formulation spaplan::solvers)

# --- the bad-input corpus: one test per line of tests/bad-inputs/cases.txt
add_test(NAME reliability.generate_inputs
         COMMAND ${CMAKE_COMMAND} -DOUT=${GEN}/generated -DBAD=${BAD} -P ${CMAKE_CURRENT_SOURCE_DIR}/generate.cmake)
set_tests_properties(reliability.generate_inputs PROPERTIES FIXTURES_SETUP bad_inputs_generated)

# Scanned as a string: the messages hold ';' and '[' (see run_case.cmake).
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${BAD}/cases.txt)
file(READ ${BAD}/cases.txt manifest)
set(index 0)
set(names "")
while(NOT manifest STREQUAL "")
  string(FIND "${manifest}" "\n" nl)
  if(nl LESS 0)
    set(line "${manifest}")
    set(manifest "")
  else()
    string(SUBSTRING "${manifest}" 0 ${nl} line)
    math(EXPR after "${nl} + 1")
    string(SUBSTRING "${manifest}" ${after} -1 manifest)
  endif()
  if(NOT line STREQUAL "" AND NOT line MATCHES "^#")
    # bad.FILE.COMMAND, and the options too when that is not unique:
    # bad.good-scenario.json.solve--time-limit-nan
    string(REGEX MATCH "^([^ ]+) \\| ([a-z-]+)([^|]*)" m "${line}")
    set(name "bad.${CMAKE_MATCH_1}.${CMAKE_MATCH_2}")
    if(name IN_LIST names)
      string(STRIP "${CMAKE_MATCH_3}" opts)
      string(REGEX REPLACE "[^A-Za-z0-9.-]+" "-" opts "${opts}")
      set(name "${name}${opts}")
    endif()
    if(name IN_LIST names)
      set(name "${name}.${index}")
    endif()
    list(APPEND names "${name}")
    add_test(NAME ${name}
             COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:spaplan> -DMANIFEST=${BAD}/cases.txt -DLINE=${index}
                     -DSRC=${BAD} -DGEN=${GEN} -P ${CMAKE_CURRENT_SOURCE_DIR}/run_case.cmake)
    if(line MATCHES "^generated/")
      set_tests_properties(${name} PROPERTIES FIXTURES_REQUIRED bad_inputs_generated)
    endif()
  endif()
  math(EXPR index "${index} + 1")
endwhile()

# --- nothing lost: a failed solve leaves an existing plan file as it was
add_test(NAME reliability.failed_solve_keeps_plan
         COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:spaplan> -DBAD=${BAD} -DWORK=${RWORK}/keep
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/keep_plan.cmake)

# --- Ctrl-C: a real SIGINT to a running solve
add_test(NAME reliability.sigint
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sigint.sh $<TARGET_FILE:spaplan> ${RWORK}/sigint)

# --- limits: every method stops on --time-limit / --node-limit / --memory-limit
add_test(NAME reliability.limits
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/limits.sh $<TARGET_FILE:spaplan> ${RWORK}/limits)
