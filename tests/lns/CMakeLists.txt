spaplan_add_test(test_lns SOURCES test_lns.cpp LIBS spaplan::lns spaplan::bnb spaplan::bench fmt::fmt)
