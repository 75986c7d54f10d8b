causeway_library(causeway_netlist
  SOURCES
    units.cpp
    suggestions.cpp
    expression_syntax.cpp
    expression_parser.cpp
    builtin_functions.cpp
    evaluate.cpp
    to_symbolic.cpp
    source_text.cpp
    value.cpp
    flow_scalars.cpp
    yaml_support.cpp
    assertion_syntax.cpp
    netlist_reader.cpp
    imports.cpp
  DEPENDS causeway_common causeway_symbolic yaml-cpp fmt::fmt)
