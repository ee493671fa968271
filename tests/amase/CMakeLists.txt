# Plans flown in AMASE (docs/uxas.md): builds AMASE from an OpenAMASE tree
# with the JDK, then plans each UxAS example with spaplan, flies the plan
# headless and checks the flight (`spaplan flown-check`). Label `amase`.
# Skipped (exit 77) without an AMASE tree, a JDK or the example scenarios.
set(SPAPLAN_AMASE_DIR "$ENV{SPAPLAN_AMASE_DIR}" CACHE PATH "OpenAMASE tree (default ../shared/amase)")
if(NOT SPAPLAN_AMASE_DIR)
  set(SPAPLAN_AMASE_DIR ${PROJECT_SOURCE_DIR}/../shared/amase)
endif()
set(SPAPLAN_UXAS_RUNS "$ENV{SPAPLAN_UXAS_RUNS}" CACHE PATH "AMASE scenarios of the UxAS examples (default ../shared/uxas-runs)")
if(NOT SPAPLAN_UXAS_RUNS)
  set(SPAPLAN_UXAS_RUNS ${PROJECT_SOURCE_DIR}/../shared/uxas-runs)
endif()
set(AMASE_BUILD ${CMAKE_CURRENT_BINARY_DIR}/amase)

add_test(NAME amase.build COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/build-amase.sh ${SPAPLAN_AMASE_DIR} ${AMASE_BUILD})
# Not RUN_SERIAL: ctest (3.25) starts a serial test only when nothing else
# runs, and it starts the deeper fixture chains of tests/app first, so a
# serial amase.build waited for the whole suite and the flights ran alone at
# its end (CI of 2026-12-21: the last 200 s of a 309 s ctest). javac takes
# 8 s next to one other test. As a dependency of the flights ctest starts it
# before them, and the flights' COSTs put them at the start of the run.
set_tests_properties(amase.build PROPERTIES SKIP_RETURN_CODE 77 LABELS amase TIMEOUT 600 COST 1000)

# name, example folder, extra fly.sh arguments. The messages come from the
# repository's copies (scenarios/uxas), the AMASE scenarios from
# SPAPLAN_UXAS_RUNS. Left out: assign-tasks (8800 s of flight).
function(spaplan_amase_test name example)
  add_test(NAME amase.fly.${name}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fly.sh $<TARGET_FILE:spaplan> ${AMASE_BUILD}
                   ${PROJECT_SOURCE_DIR}/scenarios/uxas/${example} ${SPAPLAN_UXAS_RUNS}/${example}
                   ${CMAKE_CURRENT_BINARY_DIR}/work/${name} ${ARGN})
  set_tests_properties(amase.fly.${name} PROPERTIES SKIP_RETURN_CODE 77 LABELS amase DEPENDS amase.build TIMEOUT 300)
endfunction()
foreach(example firefight heatmap-temporal temporal-test-1 temporal-test-2 temporal-test-3 temporal-test-4
        waterway-search)
  spaplan_amase_test(${example} ${example})
endforeach()
# Holds ended by AMASE's own LoiterAction countdown, and a plan with turns.
spaplan_amase_test(firefight-duration firefight --holds duration)
spaplan_amase_test(heatmap-temporal-dubins heatmap-temporal -- --travel dubins)
# Four vehicles starting together (firefight with `S|(...)`, the folder
# firefight-sync beside this file, README.md there): the plan with every
# vehicle held for the release (`spaplan amase-plan`), the four starts
# within 2 s (docs/uxas.md, "Synchronized starts in AMASE", says why).
add_test(NAME amase.fly.firefight-sync
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fly.sh $<TARGET_FILE:spaplan> ${AMASE_BUILD}
                 ${CMAKE_CURRENT_SOURCE_DIR}/firefight-sync ${SPAPLAN_UXAS_RUNS}/firefight
                 ${CMAKE_CURRENT_BINARY_DIR}/work/firefight-sync --sync-holds --tolerance 2 -- --travel dubins)
set_tests_properties(amase.fly.firefight-sync PROPERTIES SKIP_RETURN_CODE 77 LABELS amase DEPENDS amase.build TIMEOUT 300)
# The live link: `spaplan serve` connected to AMASE's TcpServer over TCP
# (a free port), the simulation at 10 x real time.
spaplan_amase_test(temporal-test-1-serve temporal-test-1 --plan-from serve)
# COST: a minute of simulated flight: ctest starts it right after amase.build
# and the longest flight below, not last.
set_tests_properties(amase.fly.temporal-test-1-serve PROPERTIES ENVIRONMENT SPAPLAN_AMASE_RATE=10 COST 800)
# The four-vehicle start through the live link: `serve --sync-holds --holds
# release` sends the held plan and, on AMASE's clock, the releases; the same
# 2 s tolerance as the file path. At 5 x real time: the vehicles fly their
# initial course while serve plans, and at 20 x a second of planning on a
# loaded machine put them 480 m (23 s) off the plan, which the critical
# vehicle's hold then lacked (flown spread 3.3 s).
add_test(NAME amase.fly.firefight-sync-serve
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fly.sh $<TARGET_FILE:spaplan> ${AMASE_BUILD}
                 ${CMAKE_CURRENT_SOURCE_DIR}/firefight-sync ${SPAPLAN_UXAS_RUNS}/firefight
                 ${CMAKE_CURRENT_BINARY_DIR}/work/firefight-sync-serve --plan-from serve --sync-holds --tolerance 2
                 -- --travel dubins)
# COST: the longest test (about 190 s), started first so that the rest of
# the suite runs beside it.
set_tests_properties(amase.fly.firefight-sync-serve PROPERTIES SKIP_RETURN_CODE 77 LABELS amase DEPENDS amase.build
                     TIMEOUT 300 COST 900 ENVIRONMENT SPAPLAN_AMASE_RATE=5)
