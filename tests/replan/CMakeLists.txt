# replan/: the library (Catch2) and `spaplan replan` end to end.
spaplan_add_test(test_replan
  SOURCES test_replan.cpp
  LIBS spaplan::replan spaplan::bnb)

set(SC ${PROJECT_SOURCE_DIR}/scenarios)
set(DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(WORK ${CMAKE_CURRENT_BINARY_DIR}/work)
file(MAKE_DIRECTORY ${WORK})

# replan_cli_test(NAME EXIT code ARGS ... [ERR first-line] [ERR_REGEX re] [OUT_REGEX re] [DEPENDS test]),
# test cli.replan.NAME, run in this folder's work directory.
function(replan_cli_test name)
  spaplan_check_cli(${name} PREFIX cli.replan WORKDIR ${WORK} ${ARGN})
endfunction()

# The plans being flown.
replan_cli_test(solve_fire EXIT 0 ARGS solve ${SC}/paper/forest-fire.json -q -o fire.json)
replan_cli_test(solve_reserve EXIT 0 ARGS solve ${DATA}/forest-fire-reserve.json -q -o reserve.json)
replan_cli_test(solve_sync EXIT 0 ARGS solve ${SC}/paper/example-3-2-sync.json -q -o sync.json)

# v1 lost at 120 s: the reserve v5 takes its drop; the whole plan verifies.
replan_cli_test(lost EXIT 0 ARGS replan ${DATA}/forest-fire-reserve.json reserve.json --at 120
                --state ${DATA}/v1-lost.json -o reserve-120.json
                OUT_REGEX "vehicle v5  completion [0-9.]+\n  D1 +atom 8 .* new\n" DEPENDS solve_reserve)
replan_cli_test(lost_verify EXIT 0 ARGS verify ${DATA}/forest-fire-reserve.json reserve-120.json OUT_REGEX "^valid"
                DEPENDS lost)
# In the paper's scenario only v1 may drop D1: nothing can replace it.
replan_cli_test(lost_infeasible EXIT 3 ARGS replan ${SC}/paper/forest-fire.json fire.json --at 150
                --state ${DATA}/v1-lost.json -o never.json
                ERR "infeasible: the rest of the mission after T = 150 cannot be flown without v1: D1@v1 (atom 8) needs v1, which is lost"
                DEPENDS solve_fire)
# v3 ready only at 400 s: the synchronized start of C moves from 206 s to 495.4 s.
replan_cli_test(late EXIT 0 ARGS replan ${SC}/paper/example-3-2-sync.json sync.json --at 100
                --state ${DATA}/v3-late.json -o sync-100.json --method milp
                OUT_REGEX "C +atom 3 +arrive +176\\.8  start +495\\.4 .* new\n" DEPENDS solve_sync)
replan_cli_test(late_verify EXIT 0 ARGS verify ${SC}/paper/example-3-2-sync.json sync-100.json OUT_REGEX "^valid"
                DEPENDS late)
# Past the end: the plan comes back unchanged.
replan_cli_test(after_end EXIT 0 ARGS replan ${SC}/paper/forest-fire.json fire.json --at 1000 -q -o fire-1000.json
                ERR "note: every objective of the plan started before T = 1000: the plan is unchanged" DEPENDS solve_fire)

# Bad input: exit 2, located.
replan_cli_test(at_nan EXIT 2 ARGS replan ${SC}/paper/forest-fire.json fire.json --at nan -o never.json
                ERR "--at: expected a non-negative finite number (seconds), got \"nan\"" DEPENDS solve_fire)
replan_cli_test(at_negative EXIT 2 ARGS replan ${SC}/paper/forest-fire.json fire.json --at=-5 -o never.json
                ERR "--at: expected a non-negative finite number (seconds), got \"-5\"" DEPENDS solve_fire)
replan_cli_test(at_missing EXIT 2 ARGS replan ${SC}/paper/forest-fire.json fire.json -o never.json
                ERR "--at is required" DEPENDS solve_fire)
replan_cli_test(unknown_vehicle EXIT 2 ARGS replan ${SC}/paper/forest-fire.json fire.json --at 100
                --state ${DATA}/unknown-vehicle.json -o never.json
                ERR "error: ${DATA}/unknown-vehicle.json: vehicles[0].id: unknown vehicle \"v9\" (expected one of: v1, v2, v3, v4)"
                DEPENDS solve_fire)
replan_cli_test(malformed_states EXIT 2 ARGS replan ${SC}/paper/forest-fire.json fire.json --at 100
                --state ${DATA}/malformed-states.json -o never.json
                ERR_REGEX "^error: .*/malformed-states\\.json:3:1: invalid JSON: " DEPENDS solve_fire)
replan_cli_test(missing_states EXIT 2 ARGS replan ${SC}/paper/forest-fire.json fire.json --at 100
                --state no-such-states.json -o never.json
                ERR "error: no-such-states.json: cannot open file: No such file or directory" DEPENDS solve_fire)

# Keep-out zones (UxAS firefight): at 107.668 s vehicle 500 follows a zone's
# edge; it is taken to be at the next corner of its route.
replan_cli_test(solve_firefight EXIT 0 ARGS solve ${SC}/uxas/firefight -q -o firefight.json)
replan_cli_test(zones EXIT 0 ARGS replan ${SC}/uxas/firefight firefight.json --at 107.668 --json -o firefight-107.json
                OUT_REGEX "\"replan\": {\n +\"at\": 107.668" DEPENDS solve_firefight)
replan_cli_test(zones_verify EXIT 0 ARGS verify ${SC}/uxas/firefight firefight-107.json OUT_REGEX "^valid" DEPENDS zones)
