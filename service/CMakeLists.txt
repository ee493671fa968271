# service: `spaplan serve`, the planner on the LMCP bus (TCP client to AMASE
# or a UxAS bridge), built on interop's LMCP codec and replan/; flight/ for
# AMASE's synchronized starts (--sync-holds).
find_package(pugixml REQUIRED)
spaplan_add_library(service
  src/service.cpp
  src/plan.cpp
  src/client.cpp
  src/responses.cpp
)
target_link_libraries(spaplan_service
  PUBLIC spaplan::interop spaplan::schedule spaplan::mission
  PRIVATE spaplan::replan spaplan::pipeline spaplan::flight spaplan::render fmt::fmt pugixml::pugixml)
