causeway_library(causeway_model
  SOURCES variable.cpp component.cpp registry.cpp records.cpp
  DEPENDS causeway_symbolic causeway_common)
