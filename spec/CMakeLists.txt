# spec: the SPA language (AST, parsers, printer, operational semantics).
spaplan_add_library(spec
  src/ast.cpp
  src/parser.cpp
  src/printer.cpp
  src/semantics.cpp
)
target_link_libraries(spaplan_spec PRIVATE fmt::fmt)
