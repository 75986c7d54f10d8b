causeway_test(component_tests
  SOURCES component_harness.cpp registry_test.cpp basic_test.cpp sources_test.cpp
          sensors_test.cpp blocks_test.cpp circuits_test.cpp
  DEPENDS causeway_components causeway_flatten)
