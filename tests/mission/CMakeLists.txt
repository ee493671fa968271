spaplan_add_test(test_mission SOURCES test_scenario.cpp test_mission.cpp test_plan_io.cpp LIBS spaplan::mission spaplan::schedule)
# Private geometry of mission/ (routing.hpp).
spaplan_add_test(test_mission_routing SOURCES test_dubins_point.cpp LIBS spaplan::mission)
target_include_directories(test_mission_routing PRIVATE ${PROJECT_SOURCE_DIR}/mission/src)
