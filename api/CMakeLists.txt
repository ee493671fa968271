# api: the public C++ API (spaplan/spaplan.hpp, docs/api.md), what the
# installed package's spaplan::spaplan target and the Python module expose.
spaplan_add_library(api src/api.cpp)
target_link_libraries(spaplan_api PUBLIC spaplan::pipeline spaplan::schedule spaplan::mission nlohmann_json::nlohmann_json
                                  PRIVATE spaplan::bench fmt::fmt)
target_compile_definitions(spaplan_api PRIVATE SPAPLAN_VERSION_STRING="${PROJECT_VERSION}")
# What a consumer links: find_package(spaplan) gives spaplan::spaplan.
add_library(spaplan::spaplan ALIAS spaplan_api)
