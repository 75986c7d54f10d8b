causeway_library(causeway_structure
  SOURCES bipartite_graph.cpp matching.cpp augment.cpp diagnostics.cpp pantelides.cpp
          dummy_derivatives.cpp blt.cpp
  DEPENDS causeway_common)
