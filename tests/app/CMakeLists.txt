# End-to-end tests of the spaplan command line.
set(SC ${PROJECT_SOURCE_DIR}/scenarios)
set(WORK ${CMAKE_CURRENT_BINARY_DIR}/work)
file(MAKE_DIRECTORY ${WORK})

# spaplan_cli_test(NAME EXIT code ARGS ... [ERR first-line] [OUT_REGEX re]), test cli.NAME.
function(spaplan_cli_test name)
  spaplan_check_cli(${name} PREFIX cli WORKDIR ${WORK} ${ARGN})
endfunction()

# The project's version (CMakeLists.txt), as spaplan::version() says it.
spaplan_cli_test(version EXIT 0 ARGS --version OUT_REGEX "^spaplan ${PROJECT_VERSION}\n")
spaplan_cli_test(parse_example EXIT 0 ARGS parse "((A@v1 + A@v2) || B@v3) . (C@v1 + C@v2 + C@v3)"
                 OUT_REGEX "^\\(\\(A@v1 \\+ A@v2\\) \\|\\| B@v3\\) \\. \\(C@v1 \\+ C@v2 \\+ C@v3\\)\n")
spaplan_cli_test(parse_uxas EXIT 0 ARGS parse --syntax uxas "|(.(p1 +(p3 p5)) .(p2 p4 p6))")
spaplan_cli_test(parse_error EXIT 2 ARGS parse "A@v1 + )"
                 ERR "spec:1:8: error: expected an objective or '(' but found ')'")
spaplan_cli_test(solve_enumerate EXIT 0 ARGS solve ${SC}/paper/example-3-2.json --method enumerate -o ex32.json
                 OUT_REGEX "status optimal")
spaplan_cli_test(verify_enumerate EXIT 0 ARGS verify ${SC}/paper/example-3-2.json ex32.json OUT_REGEX "^valid")
set_tests_properties(cli.verify_enumerate PROPERTIES DEPENDS cli.solve_enumerate)
spaplan_cli_test(solve_missing_file EXIT 2 ARGS solve does-not-exist.json
                 ERR "error: does-not-exist.json: cannot open file: No such file or directory")
spaplan_cli_test(solve_directory EXIT 2 ARGS solve ${SC}/paper)
spaplan_cli_test(bad_method EXIT 2 ARGS solve ${SC}/paper/example-3-2.json --method nope)
# Remark 3.3 of the paper: a plan valid under UxAS's `.` but not ours.
spaplan_cli_test(verify_bad_plan EXIT 1 ARGS verify ${SC}/paper/example-3-2.json
                 ${PROJECT_SOURCE_DIR}/tests/data/example-3-2-bad-plan.json
                 OUT_REGEX "^`\\.` at 1:25: C@v2 \\(atom 4\\) starts at 127\\.475 before A@v1 \\(atom 0\\) ends at 185\n$")
spaplan_cli_test(verify_bad_plan_assignment EXIT 0 ARGS verify ${SC}/paper/example-3-2.json
                 ${PROJECT_SOURCE_DIR}/tests/data/example-3-2-bad-plan.json --dot assignment OUT_REGEX "^valid")
# (A regex, not ERR: the message holds semicolons, which CMake would split.)
spaplan_cli_test(solve_infeasible EXIT 3 ARGS solve ${PROJECT_SOURCE_DIR}/tests/data/infeasible-sync.json --method enumerate
                 ERR_REGEX "^infeasible: no selection and order admits a timing \\(2 candidates\\). the first: no timing exists: B@v1 \\(atom 1\\) and C@v1 \\(atom 2\\) must start at the same instant but are both flown by v1. cyclic constraints: v1 flies B@v1 \\(atom 1\\) before C@v1 \\(atom 2\\)")
# Issue 10: exit 3 only for a proven infeasibility. alg1's later segment
# fails after its myopic first segment on a feasible mission: exit 5, and
# the record it writes is no plan to `verify`.
set(DATA ${PROJECT_SOURCE_DIR}/tests/data)
spaplan_cli_test(solve_no_plan_alg1 EXIT 5 ARGS solve ${DATA}/alg1-myopic.json --method alg1 -o alg1-none.json
                 ERR_REGEX "^no plan found \\(status unknown\\): alg1: segment 2 of 2")
spaplan_cli_test(verify_no_plan_record EXIT 1 ARGS verify ${DATA}/alg1-myopic.json alg1-none.json
                 OUT_REGEX "no plan: the file records a solve by alg1 that found none \\(status unknown\\)")
set_tests_properties(cli.verify_no_plan_record PROPERTIES DEPENDS cli.solve_no_plan_alg1)
spaplan_cli_test(solve_alg1_myopic_exact EXIT 0 ARGS solve ${DATA}/alg1-myopic.json --method bnb OUT_REGEX "status optimal")
# The Dubins bound that assumed the triangle inequality proved 124.0.
spaplan_cli_test(solve_dubins_through_point EXIT 0 ARGS solve ${DATA}/ef-dubins.json --method exact
                 OUT_REGEX "status optimal\ncost 120\\.5  lower bound 120\\.5")
spaplan_cli_test(solve_dubins_greedy_bound EXIT 0 ARGS solve ${DATA}/ef-dubins.json --method greedy
                 OUT_REGEX "lower bound (120\\.[0-5]|1[01][0-9]\\.[0-9]|[0-9]?[0-9]\\.[0-9]) ")

# `serve`: bad options and a missing message folder are bad input (exit 2)
# before any connection (tests/service/ runs it against a fake server).
spaplan_cli_test(serve_bad_port EXIT 2 ARGS serve --port 70000)
spaplan_cli_test(serve_nan_time_limit EXIT 2 ARGS serve --time-limit nan)
spaplan_cli_test(serve_missing_messages EXIT 2 ARGS serve --messages does-not-exist
                 ERR "error: does-not-exist: not a folder (expected a folder of LMCP XML messages)")
