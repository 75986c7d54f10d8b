#include "core/analysis/analyze.hpp"

#include "core/analysis/causalize.hpp"
#include "core/analysis/index_reduction.hpp"
#include "core/analysis/initial_conditions.hpp"
#include "core/analysis/working_system.hpp"

namespace causeway::analysis {

DaeForm analyze(const simplify::SimplifiedSystem& simplified) {
  const flatten::FlatSystem& flat = simplified.system;
  WorkingSystem system = make_working_system(flat);
  IndexReductionResult reduction = reduce_index(system);

  DaeForm form;
  form.model_name = flat.model_name;
  form.parameters = flat.parameters;
  form.aliases = simplified.aliases;
  causalize(system, reduction, form);
  add_initial_conditions(system, flat.initial_equations, form);
  form.sources = std::move(system.sources);

  form.stats.flat_equations = static_cast<int>(flat.equations.size());
  form.stats.flat_unknowns = static_cast<int>(flat.variables.size());
  form.stats.aliases = static_cast<int>(simplified.aliases.size());
  form.stats.differentiated_equations = reduction.differentiated_equations;
  form.stats.dummy_derivatives = reduction.dummy_derivatives;
  form.stats.structural_index = reduction.structural_index;
  return form;
}

}  // namespace causeway::analysis
