#pragma once
// The initial conditions that complete F(t0, y, y') = 0 into a square system:
// the model's initial equations, fixed start values, and (with a note) start
// values of the states that have no condition, as Modelica tools do.
#include <vector>

#include "core/analysis/dae_form.hpp"
#include "core/analysis/working_system.hpp"

namespace causeway::analysis {

// `initial_equations`: the simplified system's initial equations.
// Throws ModelError when the initial system is over-determined, naming the
// conditions that conflict.
void add_initial_conditions(WorkingSystem& system,
                            const std::vector<flatten::FlatEquation>& initial_equations,
                            DaeForm& form);

}  // namespace causeway::analysis
