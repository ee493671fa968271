# The MILP, the refinement NLP and --method exact against the enumerate
# oracle (scenarios are loaded through the app's loader: JSON and UxAS).
spaplan_add_test(test_formulation
  SOURCES test_milp.cpp test_refine.cpp test_refine_certificates.cpp test_exact.cpp test_exact_cg.cpp
  LIBS spaplan::formulation spaplan::pipeline spaplan::bench spaplan::bnb rapidcheck_catch COST 200)
