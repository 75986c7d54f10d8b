causeway_test(symbolic_tests
  SOURCES op_test.cpp expr_test.cpp traversal_test.cpp analysis_test.cpp differentiate_test.cpp
          print_test.cpp interpolation_test.cpp
  DEPENDS causeway_symbolic)
