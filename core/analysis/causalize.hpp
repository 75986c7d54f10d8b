#pragma once
// From the index-reduced working system to the solver's form: states are the
// variables with a non-dummy derivative; the rest is sorted into blocks (BLT),
// scalar blocks linear in their unknown are solved symbolically and
// substituted forward, and what remains becomes IDA's residual.
#include "core/analysis/dae_form.hpp"
#include "core/analysis/index_reduction.hpp"
#include "core/analysis/working_system.hpp"

namespace causeway::analysis {

void causalize(const WorkingSystem& system, const IndexReductionResult& reduction, DaeForm& form);

}  // namespace causeway::analysis
