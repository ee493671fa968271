spaplan_add_test(test_lns SOURCES test_lns.cpp LIBS spaplan::lns spaplan::bnb spaplan::bench fmt::fmt)
# The exact repair against a brute force: the private parts of lns/ (parts.hpp).
spaplan_add_test(test_lns_exact SOURCES test_lns_exact.cpp LIBS spaplan::lns spaplan::bnb fmt::fmt)
target_include_directories(test_lns_exact PRIVATE ${PROJECT_SOURCE_DIR}/lns/src)
# The critical removal: the private parts of lns/ (parts.hpp).
spaplan_add_test(test_lns_moves SOURCES test_lns_moves.cpp LIBS spaplan::lns spaplan::bnb spaplan::bench)
target_include_directories(test_lns_moves PRIVATE ${PROJECT_SOURCE_DIR}/lns/src)
