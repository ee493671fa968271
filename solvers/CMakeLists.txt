# solvers: a thin layer over the exact-optimization backends (COIN-OR Cbc for
# MILPs, Ipopt and NLopt for NLPs). The public headers expose only our own
# model types; every backend header and library stays private to this
# directory, so nothing else in the tree depends on COIN-OR or NLopt.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CBC REQUIRED IMPORTED_TARGET cbc)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
find_package(NLopt REQUIRED)

spaplan_add_library(solvers
  src/common.cpp
  src/milp_model.cpp
  src/nlp.cpp
  src/cbc.cpp
  src/child.cpp
  src/result_pack.cpp
  src/clp.cpp
  src/ipopt.cpp
  src/nlopt.cpp
)
# Imported targets carry their include directories as SYSTEM, which keeps the
# backends' own warnings out of our -Werror build.
target_link_libraries(spaplan_solvers PRIVATE PkgConfig::CBC PkgConfig::IPOPT NLopt::nlopt)
