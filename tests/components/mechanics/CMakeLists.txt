# Mechanics.Translational, Mechanics.Rotational and ElectricalMagnetic.Machines:
# the equations of each component (ComponentHarness) and small mechanical and
# electromechanical systems simulated end to end against analytic solutions
# and conservation laws; the conditional parts (useSupport, useHeatPort,
# stateSelect) and MSL's classic examples of both libraries.
causeway_test(mechanics_component_tests
  SOURCES translational_test.cpp translational_sources_test.cpp rotational_test.cpp
          friction_test.cpp clutch_test.cpp conditional_parts_test.cpp conditional_parts_physics_test.cpp
          state_selection_test.cpp msl_examples_test.cpp event_runs.cpp
          machines_test.cpp physics_test.cpp
          ${PROJECT_SOURCE_DIR}/tests/components/component_harness.cpp
          ${PROJECT_SOURCE_DIR}/tests/components/netlist_run.cpp
          ${PROJECT_SOURCE_DIR}/tests/e2e/csv_table.cpp
  DEPENDS causeway_pipeline causeway_components causeway_domains)
target_compile_definitions(mechanics_component_tests PRIVATE CAUSEWAY_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
