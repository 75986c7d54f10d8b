causeway_library(causeway_compile
  SOURCES tape.cpp input_layout.cpp sparse_jacobian.cpp compiled_dae.cpp initial_problem.cpp
          output_evaluator.cpp event_program.cpp event_iteration.cpp event_assertions.cpp solution_reads.cpp table_clock.cpp delay_lines.cpp
  DEPENDS causeway_analysis causeway_solve causeway_symbolic)
