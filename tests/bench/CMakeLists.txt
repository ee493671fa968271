spaplan_add_test(test_bench SOURCES test_generator.cpp test_runner.cpp LIBS spaplan::bench spaplan::schedule fmt::fmt)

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
