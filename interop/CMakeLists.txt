# interop: UxAS (LMCP XML) messages in and out, LMCP binary and its TCP framing, and the geodetic frame that
# maps latitude/longitude to the planner's local metres.
find_package(pugixml REQUIRED)
# Upstream GeographicLib installs a config file with an imported target;
# Debian (libgeographiclib-dev) ships only FindGeographicLib.cmake, which sets
# variables, so wrap those in the same target name.
find_package(GeographicLib CONFIG QUIET)
if(NOT TARGET GeographicLib::GeographicLib)
  foreach(dir /usr/share/cmake/geographiclib /usr/local/share/cmake/geographiclib)
    if(EXISTS ${dir}/FindGeographicLib.cmake)
      list(APPEND CMAKE_MODULE_PATH ${dir})
    endif()
  endforeach()
  find_package(GeographicLib MODULE REQUIRED)
  add_library(GeographicLib::GeographicLib UNKNOWN IMPORTED)
  set_target_properties(GeographicLib::GeographicLib PROPERTIES
    IMPORTED_LOCATION "${GeographicLib_LIBRARIES}"
    INTERFACE_INCLUDE_DIRECTORIES "${GeographicLib_INCLUDE_DIRS}")
endif()
# The tests check coordinates against GeographicLib directly.
set_target_properties(GeographicLib::GeographicLib PROPERTIES IMPORTED_GLOBAL TRUE)

spaplan_add_library(interop
  src/geodesy.cpp
  src/xml_util.cpp
  src/planar.cpp
  src/uxas_import.cpp
  src/uxas_messages.cpp
  src/uxas_zones.cpp
  src/uxas_fields.cpp
  src/uxas_tasks.cpp
  src/uxas_cfg.cpp
  src/lmcp.cpp
  src/amase.cpp
  src/lmcp_schema.cpp
  src/lmcp_binary.cpp
  src/lmcp_frame.cpp
)
target_link_libraries(spaplan_interop
  PUBLIC spaplan::schedule spaplan::mission spaplan::spec
  PRIVATE fmt::fmt pugixml::pugixml GeographicLib::GeographicLib)
