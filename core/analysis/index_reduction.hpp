#pragma once
// Structural index reduction on the working system: Pantelides decides which
// equations to differentiate; they are differentiated symbolically here; then
// dummy derivatives are selected with numeric pivoting at the start values.
#include <vector>

#include "core/analysis/dae_form.hpp"
#include "core/analysis/working_system.hpp"
#include "core/structure/bipartite_graph.hpp"

namespace causeway::analysis {

struct IndexReductionResult {
  std::vector<bool> is_dummy;  // per variable of the working system
  int differentiated_equations = 0;
  int dummy_derivatives = 0;
  int structural_index = 0;
};

// Extends `system` with differentiated equations and derivative variables.
// Throws ModelError naming the over- and under-determined parts when the
// model is structurally singular.
IndexReductionResult reduce_index(WorkingSystem& system);

// Builds the bipartite graph of the working system.
structure::BipartiteGraph incidence_graph(const WorkingSystem& system);

}  // namespace causeway::analysis
