spaplan_add_test(test_gaps SOURCES test_gaps.cpp LIBS spaplan::pipeline spaplan::bench fmt::fmt COST 300)
spaplan_add_test(test_claims SOURCES test_claims.cpp LIBS spaplan::pipeline fmt::fmt)

# The long soak of the claims test (docs/reliability.md): not in the normal
# suite; `cmake -DSPAPLAN_SOAK=ON` then `ctest -L soak`.
option(SPAPLAN_SOAK "Register the long soak of every claim against enumerate (ctest -L soak)" OFF)
if(SPAPLAN_SOAK)
  set(SPAPLAN_SOAK_CASES 2000 CACHE STRING "Cases per travel model in the soak")
  add_test(NAME soak.claims COMMAND test_claims)
  set_tests_properties(soak.claims PROPERTIES LABELS soak TIMEOUT 0
                       ENVIRONMENT "SPAPLAN_CLAIMS_CASES=${SPAPLAN_SOAK_CASES};SPAPLAN_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endif()
