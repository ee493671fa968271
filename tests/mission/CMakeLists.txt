spaplan_add_test(test_mission SOURCES test_scenario.cpp test_mission.cpp LIBS spaplan::mission)
# Routing: the private geometry of mission/ (routing.hpp), and travel around
# keep-out zones on the UxAS examples (imported by interop/, planned by bnb/).
spaplan_add_test(test_mission_routing SOURCES test_dubins_point.cpp test_routing.cpp
                 LIBS spaplan::mission spaplan::interop spaplan::bnb)
target_include_directories(test_mission_routing PRIVATE ${PROJECT_SOURCE_DIR}/mission/src)
