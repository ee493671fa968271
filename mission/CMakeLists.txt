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
if(NOT TARGET ompl::ompl AND (ompl_FOUND OR OMPL_FOUND))
  find_library(SPAPLAN_OMPL_LIBRARY NAMES ompl HINTS ${OMPL_LIBRARY_DIR} ${OMPL_LIBRARY_DIRS})
  if(SPAPLAN_OMPL_LIBRARY)
    # A target (the name OMPL 1.6's own config exports), so that the
    # installed package names it and its config finds it again
    # (cmake/spaplanConfig.cmake.in) instead of a path of this machine.
    add_library(ompl::ompl UNKNOWN IMPORTED)
    set_target_properties(ompl::ompl PROPERTIES IMPORTED_LOCATION "${SPAPLAN_OMPL_LIBRARY}"
                                                INTERFACE_INCLUDE_DIRECTORIES "${OMPL_INCLUDE_DIRS}")
  endif()
endif()
if(TARGET ompl::ompl)
  target_link_libraries(spaplan_mission PRIVATE ompl::ompl)
  target_compile_definitions(spaplan_mission PUBLIC SPAPLAN_HAVE_OMPL)
else()
  message(WARNING "OMPL not found (Debian: libompl-dev): the dubins travel model is disabled")
endif()
