spaplan_add_test(test_api SOURCES test_api.cpp LIBS spaplan::spaplan)
