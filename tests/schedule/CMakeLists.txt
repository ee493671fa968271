spaplan_add_test(test_schedule
  SOURCES test_timing.cpp test_timing_constraints.cpp test_verify.cpp test_enumerate.cpp test_observation.cpp
          test_assignment_order.cpp test_structure.cpp test_contract.cpp test_plan_io.cpp
  LIBS spaplan::schedule rapidcheck_catch fmt::fmt)

# The verifier is independent of the term-structure module: the same test
# against the real library and against each broken structure module
# (schedule/CMakeLists.txt, spaplan_schedule_with_structure).
spaplan_add_test(test_verifier_independent SOURCES test_independent.cpp LIBS spaplan::schedule fmt::fmt)
foreach(mutant 1 2 3)
  spaplan_schedule_with_structure(spaplan_schedule_mutant${mutant} MUTANT ${mutant})
  spaplan_add_test(test_verifier_vs_mutant${mutant} SOURCES test_independent.cpp LIBS spaplan_schedule_mutant${mutant} fmt::fmt)
  target_compile_definitions(test_verifier_vs_mutant${mutant} PRIVATE SPAPLAN_STRUCTURE_MUTANT=${mutant})
endforeach()
