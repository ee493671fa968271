find_package(pugixml REQUIRED)
spaplan_add_test(test_service
  SOURCES test_service.cpp
  LIBS spaplan::service spaplan::interop spaplan::bnb pugixml::pugixml fmt::fmt)
