# One test folder per module; the test-support library (support/: the
# Catch2 main and the shared helpers) linked into every test program.
find_package(Catch2 2.13 REQUIRED)
find_package(rapidcheck REQUIRED)
include(Catch)

# The test programs' own code compiles at -O1 -g1 in the default build type
# (RelWithDebInfo: -O2 -g), at -O0 -g1 in the sanitizer build: a third less
# compile time for Catch2's and RapidCheck's templates (half under ASan),
# with line tables for stack traces. The libraries under test keep the
# build type's flags (docs/reliability.md, "CI time").
option(SPAPLAN_TEST_FAST_FLAGS "Compile test programs at -O1 -g1 (sanitizers: -O0 -g1) in RelWithDebInfo" ON)

add_subdirectory(support)

# spaplan_add_test(NAME SOURCES sources... LIBS libs... [COST n])
# COST: for the programs whose tests are the longest under the sanitizers.
# A fresh build has no timings for ctest to schedule by, so it would start
# them in test order and run the last long one alone on one core; with a
# COST they start first (below the AMASE flights' 800-1000 and
# package.consumer's 500, which are longer still).
function(spaplan_add_test name)
  cmake_parse_arguments(T "" "COST" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE spaplan_test_support spaplan_warnings ${T_LIBS})
  if(SPAPLAN_TEST_FAST_FLAGS AND SPAPLAN_SANITIZE)
    # Under ASan + UBSan -O0 halves a test program's compile time against
    # -O1 (test_bnb: 60 s to 32 s of CPU) and costs its run a tenth (75 s to
    # 82 s); the libraries under test keep -O1 (docs/reliability.md, "CI time").
    target_compile_options(${name} PRIVATE "$<$<CONFIG:RelWithDebInfo>:-O0;-g1>")
  elseif(SPAPLAN_TEST_FAST_FLAGS)
    target_compile_options(${name} PRIVATE "$<$<CONFIG:RelWithDebInfo>:-O1;-g1>")
  endif()
  set(props ENVIRONMENT "SPAPLAN_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  if(DEFINED T_COST)
    list(APPEND props COST ${T_COST})
  endif()
  catch_discover_tests(${name} PROPERTIES ${props})
endfunction()

# spaplan_check_cli(NAME [PREFIX p] WORKDIR dir EXIT code ARGS ... [ERR first-line] [ERR_REGEX re]
#                   [ERR_HAS text] [OUT_REGEX re] [OUT_HAS text] [DEPENDS name]):
# one run of the spaplan command line checked by tests/support/check_cli.cmake
# (exit code, stderr's first line, text that stderr / stdout must contain or
# match), as test PREFIX.NAME; DEPENDS names a test of the same PREFIX.
function(spaplan_check_cli name)
  cmake_parse_arguments(T "" "PREFIX;WORKDIR;EXIT;ERR;ERR_REGEX;ERR_HAS;OUT_REGEX;OUT_HAS;DEPENDS" "ARGS" ${ARGN})
  set(full ${name})
  if(DEFINED T_PREFIX)
    set(full ${T_PREFIX}.${name})
  endif()
  # add_test would split a list at its semicolons: pass the arguments
  # joined by a separator that the script splits again.
  list(JOIN T_ARGS "@@" joined)
  set(defs -DEXE=$<TARGET_FILE:spaplan> "-DARGS=${joined}" -DEXIT=${T_EXIT} -DWORKDIR=${T_WORKDIR})
  foreach(k ERR ERR_REGEX ERR_HAS OUT_REGEX OUT_HAS)
    if(DEFINED T_${k})
      list(APPEND defs "-D${k}=${T_${k}}")
    endif()
  endforeach()
  add_test(NAME ${full} COMMAND ${CMAKE_COMMAND} ${defs} -P ${PROJECT_SOURCE_DIR}/tests/support/check_cli.cmake)
  if(DEFINED T_DEPENDS)
    if(DEFINED T_PREFIX)
      set(T_DEPENDS ${T_PREFIX}.${T_DEPENDS})
    endif()
    set_tests_properties(${full} PROPERTIES DEPENDS ${T_DEPENDS})
  endif()
endfunction()

add_subdirectory(spec)
add_subdirectory(mission)
add_subdirectory(schedule)
add_subdirectory(interop)
add_subdirectory(bnb)
add_subdirectory(lns)
add_subdirectory(api)
add_subdirectory(python)
add_subdirectory(render)
add_subdirectory(flight)
add_subdirectory(amase)
add_subdirectory(solvers)
add_subdirectory(colgen)
add_subdirectory(formulation)
add_subdirectory(scenarios)
add_subdirectory(app)
add_subdirectory(replan)
add_subdirectory(service)
add_subdirectory(reliability)
add_subdirectory(bench)
add_subdirectory(gaps)
add_subdirectory(pipeline)
add_subdirectory(package)
