find_package(pugixml REQUIRED)
spaplan_add_test(test_flight
  SOURCES test_flight.cpp
  LIBS spaplan::flight spaplan::interop spaplan::bnb pugixml::pugixml)

# The command line: the thinned AMASE record of temporal-test-3 against its
# plan, and bad input (exit 2, a located message).
set(FLIGHT_DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(FLIGHT_WORK ${CMAKE_CURRENT_BINARY_DIR}/work)
file(MAKE_DIRECTORY ${FLIGHT_WORK})
function(spaplan_flight_cli_test name)
  spaplan_check_cli(${name} PREFIX cli.flight WORKDIR ${FLIGHT_WORK} ${ARGN})
endfunction()
spaplan_flight_cli_test(check_sample EXIT 0
  ARGS flown-check ${PROJECT_SOURCE_DIR}/scenarios/uxas/temporal-test-3 ${FLIGHT_DATA}/temporal-test-3-plan.json
       ${FLIGHT_DATA}/temporal-test-3-record.xml --svg sample-flown.svg
  OUT_HAS "check passed: every objective reached in the planned order")
spaplan_flight_cli_test(check_no_record EXIT 2
  ARGS flown-check ${PROJECT_SOURCE_DIR}/scenarios/uxas/temporal-test-3 ${FLIGHT_DATA}/temporal-test-3-plan.json
       no-such-record.xml
  ERR_HAS "no-such-record.xml: cannot read")
spaplan_flight_cli_test(scenario_bad_response EXIT 2
  ARGS amase-scenario ${FLIGHT_DATA}/temporal-test-3-record.xml ${FLIGHT_DATA}/temporal-test-3-plan.json -o out.xml
  ERR_HAS "malformed XML")
# amase-plan: the four-vehicle synchronized start (tests/amase/firefight-sync)
# gets its holds, verified; a plan that does not verify is refused.
spaplan_flight_cli_test(amase_plan_solve EXIT 0
  ARGS solve ${PROJECT_SOURCE_DIR}/tests/amase/firefight-sync -q --deterministic -o firefight-sync.json)
spaplan_flight_cli_test(amase_plan EXIT 0
  ARGS amase-plan ${PROJECT_SOURCE_DIR}/tests/amase/firefight-sync firefight-sync.json -o firefight-sync-held.json
       --lmcp firefight-sync-held.xml
  ERR_HAS "sync start moved: 512.9 s -> 590.4 s")
set_tests_properties(cli.flight.amase_plan PROPERTIES DEPENDS cli.flight.amase_plan_solve)
spaplan_flight_cli_test(amase_plan_verify EXIT 0
  ARGS verify ${PROJECT_SOURCE_DIR}/tests/amase/firefight-sync firefight-sync-held.json OUT_HAS "valid: bnb+sync-holds")
set_tests_properties(cli.flight.amase_plan_verify PROPERTIES DEPENDS cli.flight.amase_plan)
spaplan_flight_cli_test(amase_plan_invalid EXIT 1
  ARGS amase-plan ${PROJECT_SOURCE_DIR}/tests/amase/firefight-sync ${FLIGHT_DATA}/temporal-test-3-plan.json
       -o never.json
  ERR_HAS "invalid plan: 15 violations")
