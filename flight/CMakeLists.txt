# flight: a plan against its flight in AMASE. Matches recorded vehicle states
# to the plan's objectives: order, start times, synchronized starts.
add_library(spaplan_flight
  src/check.cpp
)
add_library(spaplan::flight ALIAS spaplan_flight)
target_include_directories(spaplan_flight PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(spaplan_flight PUBLIC spaplan::schedule spaplan::interop spaplan::render PRIVATE spaplan_warnings fmt::fmt)
