# IdealTransformer, TriggeredSampler and the boost converter example, simulated
# through the pipeline against hand calculations.
causeway_test(extra_component_tests
  SOURCES extra_test.cpp
          ${PROJECT_SOURCE_DIR}/tests/components/netlist_run.cpp
          ${PROJECT_SOURCE_DIR}/tests/components/component_harness.cpp
          ${PROJECT_SOURCE_DIR}/tests/e2e/csv_table.cpp
  DEPENDS causeway_pipeline causeway_components causeway_domains)
target_compile_definitions(extra_component_tests PRIVATE CAUSEWAY_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
