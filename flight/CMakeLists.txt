# flight: a plan against its flight in AMASE. Matches recorded vehicle states
# to the plan's objectives: order, start times, synchronized starts; and
# makes a plan's synchronized starts flyable there (holds for every vehicle).
spaplan_add_library(flight
  src/check.cpp
  src/sync_holds.cpp
)
target_link_libraries(spaplan_flight PUBLIC spaplan::schedule spaplan::interop spaplan::render PRIVATE fmt::fmt)
