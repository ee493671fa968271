# cmake -DSETTINGS=package_settings.cmake -P run_consumer.cmake: installs the
# build into PREFIX, configures and builds the consumer project against it
# (one build type, no flags: the smallest build), runs its programs and
# checks what they print.
include(${SETTINGS})

function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (exit ${rc}):\n${ARGN}\n--- stdout\n${out}\n--- stderr\n${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
  set(err "${err}" PARENT_SCOPE)
endfunction()

function(expect what text)
  foreach(re IN LISTS ARGN)
    if(NOT text MATCHES "${re}")
      message(FATAL_ERROR "${what}: expected output matching \"${re}\", got:\n${text}")
    endif()
  endforeach()
endfunction()

file(REMOVE_RECURSE ${PREFIX} ${CONSUMER_BUILD})
run("cmake --install" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${PREFIX})
foreach(f lib/cmake/spaplan/spaplanConfig.cmake lib/cmake/spaplan/spaplanConfigVersion.cmake
          lib/cmake/spaplan/spaplanTargets.cmake include/spaplan/spaplan.hpp include/spaplan/app/cli.hpp bin/spaplan)
  if(NOT EXISTS ${PREFIX}/${f})
    message(FATAL_ERROR "cmake --install put no ${f} under ${PREFIX}")
  endif()
endforeach()
# Solver headers stay in solvers/: no installed header names one. The
# headers installed are those the install just listed in its manifest.
file(STRINGS ${BUILD_DIR}/install_manifest.txt installed)
foreach(h IN LISTS installed)
  if(NOT h MATCHES "\\.hpp$")
    continue()
  endif()
  file(STRINGS ${h} leak REGEX "#include *[<\"](coin/|coin-or/|Cbc|Clp|Coin|Osi|Ipopt|IpIpopt|IpTNLP|nlopt)")
  if(leak)
    message(FATAL_ERROR "${h} includes a solver header: ${leak}")
  endif()
endforeach()

set(configure ${CMAKE_COMMAND} -S ${CONSUMER_SOURCE} -B ${CONSUMER_BUILD} -G ${GENERATOR}
    -DCMAKE_PREFIX_PATH=${PREFIX} -DCMAKE_CXX_COMPILER=${CXX} -DCMAKE_BUILD_TYPE=)
if(LAUNCHER)
  # ccache as in this build (CMakeLists.txt, SPAPLAN_CCACHE). A list, so
  # through an initial cache file rather than the command line.
  file(WRITE ${CONSUMER_BUILD}-cache.cmake "set(CMAKE_CXX_COMPILER_LAUNCHER \"${LAUNCHER}\" CACHE STRING \"\")\n")
  list(APPEND configure -C ${CONSUMER_BUILD}-cache.cmake)
endif()
run("configuring the consumer" ${configure})
run("building the consumer" ${CMAKE_COMMAND} --build ${CONSUMER_BUILD} -j2)

run("solve_exact" ${CONSUMER_BUILD}/solve_exact ${SCENARIO})
expect("solve_exact" "${out}" "method exact, status optimal, verified" "cost [0-9.]+  lower bound [0-9.]+  gap 0.00%")
message(STATUS "solve_exact:\n${out}")

set(my ${CONSUMER_BUILD}/my_spaplan)
run("my_spaplan solve --method mine" ${my} solve --method mine ${SCENARIO})
expect("my_spaplan solve --method mine" "${out}" "method mine +objective [a-z]+ +status feasible" "lower bound none")
run("my_spaplan solve --method mine --mine-order listed" ${my} solve --method mine --mine-order listed --json ${SCENARIO})
expect("my_spaplan solve --mine-order listed" "${out}" "\"method\": \"mine\"")
run("my_spaplan solve --help" ${my} solve --help)
expect("my_spaplan solve --help" "${out}" "--method TEXT:{[a-z0-9,_-]*,mine,broken}" "--mine-order TEXT:{nearest,listed}")
run("my_spaplan options" ${my} options)
expect("my_spaplan options" "${out}" "\nmine +nearest neighbour" "\nmine_order +--mine-order +choice")
run("my_spaplan bench" ${my} bench --methods mine,greedy --family parallel --vehicles 2 --tasks 4 --seeds 1)
# Per method: runs, plans, proven optimal, errors (a plan failing the
# verifier would be an error row).
expect("my_spaplan bench" "${out}" "\\| mine \\| 1 \\| 1 \\| 0 \\| 0 \\|" "\\| greedy \\| 1 \\| 1 \\|")
expect("my_spaplan bench (stderr)" "${err}" "0 error rows, 0 verification failures")

# A user planner's plans are verified like every other: one that fails is
# an internal error (exit 4), never printed.
execute_process(COMMAND ${my} solve --method broken ${SCENARIO} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 4 OR NOT out STREQUAL "")
  message(FATAL_ERROR "my_spaplan solve --method broken: expected exit 4 and no output, got ${rc}:\n${out}\n${err}")
endif()
expect("my_spaplan solve --method broken" "${err}" "the broken plan fails verification")
