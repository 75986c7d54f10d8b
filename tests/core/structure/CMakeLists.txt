causeway_test(structure_tests
  SOURCES bipartite_graph_test.cpp matching_test.cpp pantelides_test.cpp
          dummy_derivatives_test.cpp blt_test.cpp diagnostics_test.cpp augment_test.cpp
  DEPENDS causeway_structure)
