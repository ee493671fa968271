find_package(pugixml REQUIRED)
spaplan_add_test(test_flight
  SOURCES test_flight.cpp test_amase_files.cpp
  LIBS spaplan::flight spaplan::interop spaplan::bnb pugixml::pugixml)
