# lns: adaptive large neighbourhood search over plans (`--method lns`),
# started from the tree search's greedy dive.
spaplan_add_library(lns
  src/parts.cpp
  src/order.cpp
  src/moves.cpp
  src/insert.cpp
  src/exact.cpp
  src/search.cpp
  src/portfolio.cpp
  src/lns_planner.cpp
)
find_package(Threads REQUIRED)
target_link_libraries(spaplan_lns PUBLIC spaplan::schedule PRIVATE spaplan::bnb Threads::Threads)
