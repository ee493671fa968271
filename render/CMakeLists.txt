# render: plan pictures (SVG map of the paths, Gantt timeline). Standalone
# SVG text from a tiny writer of our own, so no graphics library is needed.
add_library(spaplan_render
  src/svg_writer.cpp
  src/common.cpp
  src/map.cpp
  src/map_layers.cpp
  src/gantt.cpp
)
add_library(spaplan::render ALIAS spaplan_render)
target_include_directories(spaplan_render PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(spaplan_render PUBLIC spaplan::schedule PRIVATE spaplan_warnings fmt::fmt)
