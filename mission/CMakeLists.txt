# mission: vehicles, tasks, geometry and the scenario file format.
spaplan_add_library(mission
  src/scenario.cpp
  src/mission.cpp
  src/geometry.cpp
  src/routing.cpp
  src/dubins_point.cpp
)
# json_input.hpp, a public header, uses fmt and nlohmann/json.
target_link_libraries(spaplan_mission PUBLIC fmt::fmt nlohmann_json::nlohmann_json)

# Keep-out routing: Boost.Geometry (buffers, intersection tests) and
# Boost.Graph (Dijkstra), header-only.
find_package(Boost 1.74 REQUIRED)
target_link_libraries(spaplan_mission PRIVATE Boost::headers)
# Dubins legs: OMPL (Debian libompl-dev). Optional: without it the dubins
# travel model is an input error. OMPL 1.5's config sets variables only, and
# its OMPL_LIBRARIES names Boost libraries Debian does not ship as -dev, so
# link just libompl.
find_package(ompl CONFIG QUIET)
if(ompl_FOUND OR OMPL_FOUND)
  find_library(SPAPLAN_OMPL_LIBRARY NAMES ompl HINTS ${OMPL_LIBRARY_DIR} ${OMPL_LIBRARY_DIRS})
endif()
if(SPAPLAN_OMPL_LIBRARY)
  target_include_directories(spaplan_mission SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
  target_link_libraries(spaplan_mission PRIVATE ${SPAPLAN_OMPL_LIBRARY})
  target_compile_definitions(spaplan_mission PUBLIC SPAPLAN_HAVE_OMPL)
else()
  message(WARNING "OMPL not found (Debian: libompl-dev): the dubins travel model is disabled")
endif()
