# The test-support library: the Catch2 main shared by all test programs and
# the helpers the test folders share (include "spaplan/testing/NAME.hpp"):
#   instances.hpp     missions from JSON text or a scenario, parallel points
#   random_specs.hpp  random small missions (rapidcheck and seeded)
#   terms.hpp         SPA terms built by hand, shape strings, random terms
#   scenarios.hpp     the scenarios in scenarios/ (needs spaplan::pipeline)
#   uxas.hpp          the UxAS examples, scratch folders
#   lmcp_compare.hpp  LMCP XML compared by meaning (needs pugixml)
# check_cli.cmake beside this file is the script behind spaplan_check_cli.
add_library(spaplan_test_support STATIC catch_main.cpp)
target_include_directories(spaplan_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(spaplan_test_support PUBLIC Catch2::Catch2 rapidcheck spaplan::schedule fmt::fmt)
target_link_libraries(spaplan_test_support PRIVATE spaplan_warnings)
target_compile_definitions(spaplan_test_support PUBLIC SPAPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(SPAPLAN_SANITIZE)
  # testing::objectives_for (scenarios.hpp) reads it.
  target_compile_definitions(spaplan_test_support PUBLIC SPAPLAN_SANITIZED=1)
endif()
if(SPAPLAN_TEST_FAST_FLAGS)
  target_compile_options(spaplan_test_support PRIVATE "$<$<CONFIG:RelWithDebInfo>:-O1;-g1>")
endif()
