# render: plan pictures (SVG map of the paths, Gantt timeline). Standalone
# SVG text from a tiny writer of our own, so no graphics library is needed.
spaplan_add_library(render
  src/svg_writer.cpp
  src/common.cpp
  src/map.cpp
  src/map_layers.cpp
  src/gantt.cpp
  src/convergence.cpp
)
target_link_libraries(spaplan_render PUBLIC spaplan::schedule PRIVATE fmt::fmt)
