# flight: a plan against its flight in AMASE. Matches recorded vehicle states
# to the plan's objectives: order, start times, synchronized starts.
spaplan_add_library(flight
  src/check.cpp
)
target_link_libraries(spaplan_flight PUBLIC spaplan::schedule spaplan::interop spaplan::render PRIVATE fmt::fmt)
