# The table of scenarios with expected optimal costs (expected_costs.csv):
# every method that proves optimality must reproduce each row.
spaplan_add_test(test_scenarios SOURCES test_table.cpp LIBS spaplan::pipeline)
