spaplan_add_test(test_bnb
  SOURCES test_tree_search.cpp test_oracle.cpp test_properties.cpp test_planners.cpp test_claims.cpp test_joint.cpp
          test_floor.cpp test_early_plan.cpp test_chain.cpp
  LIBS spaplan::bnb spaplan::bench rapidcheck_catch COST 100)
