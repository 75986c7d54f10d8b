causeway_test(compile_tests
  SOURCES tape_test.cpp sparse_jacobian_test.cpp input_layout_test.cpp compiled_dae_test.cpp
          initial_problem_test.cpp output_evaluator_test.cpp
  DEPENDS causeway_compile causeway_instantiate causeway_components causeway_domains)
target_compile_definitions(compile_tests PRIVATE CAUSEWAY_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
