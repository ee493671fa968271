# service: `spaplan serve`, the planner on the LMCP bus (TCP client to AMASE
# or a UxAS bridge), built on interop's LMCP codec and replan/.
find_package(pugixml REQUIRED)
add_library(spaplan_service
  src/service.cpp
  src/client.cpp
)
add_library(spaplan::service ALIAS spaplan_service)
target_include_directories(spaplan_service PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(spaplan_service
  PUBLIC spaplan::interop spaplan::schedule spaplan::mission
  PRIVATE spaplan::replan spaplan::pipeline spaplan_warnings fmt::fmt pugixml::pugixml)
