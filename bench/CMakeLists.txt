# bench/: the benchmark runner and instance generator (library spaplan_bench,
# always built: `spaplan bench` and `spaplan generate` use it), and the Google
# Benchmark micro-benchmarks (only with -DSPAPLAN_BUILD_BENCH=ON).
spaplan_add_library(bench
  src/generator.cpp
  src/runner.cpp
  src/report.cpp
  src/external.cpp
  src/gap.cpp
  src/convergence.cpp
)
target_link_libraries(spaplan_bench PUBLIC spaplan::schedule PRIVATE spaplan::pipeline fmt::fmt)

if(SPAPLAN_BUILD_BENCH)
  # Google Benchmark targets (configure with -DSPAPLAN_BUILD_BENCH=ON).
  find_package(benchmark REQUIRED)
  add_executable(bench_bnb bnb_speed.cpp)
  # Its instances are the tests' parallel point tasks (a header of the test
  # support library, used alone: no Catch2).
  target_include_directories(bench_bnb PRIVATE ${PROJECT_SOURCE_DIR}/tests/support/include)
  target_link_libraries(bench_bnb PRIVATE spaplan::bnb benchmark::benchmark fmt::fmt spaplan_warnings)
  # Warm against cold starts of the MILP (docs/results.md); a plain program.
  add_executable(bench_warm_start warm_start.cpp)
  target_link_libraries(bench_warm_start PRIVATE spaplan::formulation spaplan::bnb fmt::fmt spaplan_warnings)
endif()
