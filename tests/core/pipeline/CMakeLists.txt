causeway_test(pipeline_tests
  SOURCES output_selection_test.cpp pipeline_test.cpp assertions_test.cpp
  DEPENDS causeway_pipeline causeway_components causeway_domains)
target_compile_definitions(pipeline_tests PRIVATE CAUSEWAY_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
