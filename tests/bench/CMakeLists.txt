spaplan_add_test(test_bench SOURCES test_generator.cpp test_runner.cpp test_external.cpp LIBS spaplan::bench spaplan::schedule fmt::fmt)

# The subcommands end to end, tests cli.NAME.
set(BENCH_WORK ${CMAKE_CURRENT_BINARY_DIR}/work)
file(MAKE_DIRECTORY ${BENCH_WORK})
function(spaplan_bench_cli name)
  spaplan_check_cli(${name} PREFIX cli WORKDIR ${BENCH_WORK} ${ARGN})
endfunction()
spaplan_bench_cli(generate_stdout EXIT 0 ARGS generate --family sync --vehicles 2 --tasks 5 --seed 3
                  OUT_REGEX "\"name\": \"sync-v2-t5-s3\"")
spaplan_bench_cli(generate_bad_family EXIT 2 ARGS generate --family nope --vehicles 2 --tasks 5)
spaplan_bench_cli(bench_csv EXIT 0 ARGS bench --family chain,parallel --vehicles 2 --tasks 2-3 --seeds 1 --methods enumerate,greedy,bnb --csv -
                  OUT_REGEX "^instance,family,vehicles,tasks,seed,objectives,method,status,cost,lower_bound,gap,seconds,nodes,message\nchain-v2-t2-s1,chain,2,2,1,[0-9]+,enumerate,optimal,")
spaplan_bench_cli(bench_shard_no_header EXIT 0 ARGS bench --vehicles 2 --tasks 3 --seeds 1-3 --methods enumerate --shard 2/3 --no-header --csv -
                  OUT_REGEX "^mixed-v2-t3-s2,mixed,2,3,2,")
spaplan_bench_cli(bench_unknown_method EXIT 2 ARGS bench --vehicles 2 --tasks 3 --seeds 1 --methods enumerate,nope)
spaplan_bench_cli(bench_bad_shard EXIT 2 ARGS bench --vehicles 2 --tasks 3 --seeds 1 --shard 4/3)
spaplan_bench_cli(bench_files EXIT 0 ARGS bench ${PROJECT_SOURCE_DIR}/scenarios/paper/example-3-2.json --methods enumerate,bnb
                  OUT_REGEX "example-3-2")

# Plans made elsewhere (issue 16): `gap` on plan files, `bench --external`.
set(EX32 ${PROJECT_SOURCE_DIR}/scenarios/paper/example-3-2.json)
set(BAD_PLAN ${PROJECT_SOURCE_DIR}/tests/data/example-3-2-bad-plan.json)
spaplan_bench_cli(gap_solve_exact EXIT 0 ARGS solve ${EX32} --method exact -o gap-exact.json OUT_REGEX "status optimal")
# The exact optimum against the bound exact proves: gap 0 (the message
# says it meets the proven bound; the status stays the file's feasible).
spaplan_bench_cli(gap_exact_plan EXIT 0 ARGS gap ${EX32} gap-exact.json DEPENDS gap_solve_exact
                  OUT_REGEX "Bound: [0-9.]+, proven by exact\\..*\n\\| example-3-2 \\| exact \\(gap-exact\\.json\\) \\| gap-exact\\.json \\| feasible \\| [0-9.]+ \\|  \\| 0\\.00% \\| an optimum: the verified cost meets the proven bound")
spaplan_bench_cli(gap_csv EXIT 0 ARGS gap ${EX32} --bound-method greedy,exact gap-exact.json --csv - --deterministic
                  DEPENDS gap_solve_exact
                  OUT_REGEX "^instance,family,vehicles,tasks,seed,objectives,method,status,cost,lower_bound,gap,seconds,nodes,message\nexample-3-2,,3,3,0,6,greedy,[^\n]*\nexample-3-2,,3,3,0,6,exact,optimal,[^\n]*\nexample-3-2,,3,3,0,6,exact \\(gap-exact\\.json\\),feasible,[0-9.]+,,0\\.000000,0\\.0000,,")
spaplan_bench_cli(gap_user_bound EXIT 0 ARGS gap ${EX32} gap-exact.json --bound 100 DEPENDS gap_solve_exact
                  OUT_HAS "Bound: 100, given with --bound: yours, not proven here.")
# Remark 3.3's plan: reported with the verifier's message, never scored.
spaplan_bench_cli(gap_invalid_plan EXIT 1 ARGS gap ${EX32} ${BAD_PLAN} gap-exact.json DEPENDS gap_solve_exact
                  OUT_REGEX "\\| hand \\| [^|]*example-3-2-bad-plan\\.json \\| error \\|  \\|  \\|  \\| plan fails verification \\(1 violation\\): `\\.` at 1:25: C@v2 \\(atom 4\\) starts at 127\\.475 before A@v1 \\(atom 0\\) ends at 185 \\|"
                  ERR_HAS "invalid: 1 of 2 plans")
spaplan_bench_cli(gap_missing_plan EXIT 2 ARGS gap ${EX32} does-not-exist.json
                  ERR "error: does-not-exist.json: cannot open file: No such file or directory")
spaplan_bench_cli(gap_bad_bound EXIT 2 ARGS gap ${EX32} ${BAD_PLAN} --bound -1)
spaplan_bench_cli(gap_bound_and_method EXIT 2 ARGS gap ${EX32} ${BAD_PLAN} --bound 1 --bound-method exact)
spaplan_bench_cli(gap_unknown_method EXIT 2 ARGS gap ${EX32} ${BAD_PLAN} --bound-method nope)

# `spaplan solve` itself as the outside program.
spaplan_bench_cli(bench_external_solve EXIT 0 ARGS bench --vehicles 2 --tasks 3 --seeds 1-2 --methods exact --csv -
                  --external "mine=$<TARGET_FILE:spaplan> solve --method greedy {scenario} -o {plan} --quiet"
                  OUT_REGEX "mixed-v2-t3-s1,mixed,2,3,1,[0-9]+,exact,optimal,[^\n]*\nmixed-v2-t3-s1,mixed,2,3,1,[0-9]+,mine,(optimal|feasible),[0-9.]+,,[0-9.]+,")
spaplan_bench_cli(bench_external_fails EXIT 0 ARGS bench ${EX32} --methods exact --csv -
                  --external "echo it broke >&2 && exit 3 # {plan}"
                  OUT_REGEX ",external,error,,,,[0-9.]+,,the command exited with code 3. stderr: it broke\n")
spaplan_bench_cli(bench_external_sleeps EXIT 0 ARGS bench ${EX32} --methods greedy --csv - --time-limit 1 --grace 0.2
                  --external "slow=sleep 60 # {plan}"
                  OUT_REGEX ",slow,time_limit,,,,[0-9.]+,,killed: still running 0\\.2 s after the time limit of 1 s"
                  ERR_HAS "KILLED: slow on example-3-2")
# (The scenario after --external: one command per --external.)
spaplan_bench_cli(bench_external_invalid EXIT 1 ARGS bench --methods exact --csv -
                  --external "hand=cp ${BAD_PLAN} {plan}" ${EX32}
                  OUT_HAS ",hand,error,,,,"
                  ERR_HAS "INVALID PLAN: hand on example-3-2 (1 violation):")
spaplan_bench_cli(bench_external_no_placeholder EXIT 2 ARGS bench ${EX32} --methods exact --external "true"
                  ERR "error: --external: \"true\": the command has no {plan} (where it must write its plan)")
