causeway_test(instantiate_tests
  SOURCES type_resolver_test.cpp scope_test.cpp instantiate_test.cpp
  DEPENDS causeway_instantiate causeway_flatten causeway_components causeway_domains)
