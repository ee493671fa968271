spaplan_add_test(test_schedule
  SOURCES test_timing.cpp test_timing_constraints.cpp test_verify.cpp test_enumerate.cpp test_observation.cpp
          test_assignment_order.cpp test_plan_io.cpp
  LIBS spaplan::schedule rapidcheck_catch fmt::fmt)
