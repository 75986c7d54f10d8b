#include <algorithm>
#include <cstdio>

#include "core/pipeline/pipeline.hpp"
#include "core/structure/bipartite_graph.hpp"
#include "core/symbolic/analysis.hpp"
#include "core/symbolic/print.hpp"
#include "tools/commands/commands.hpp"

namespace causeway::tools {

int check_command(const std::string& file, const std::vector<std::string>& sets, bool verbose) {
  pipeline::BuiltModel model = pipeline::build_model(file, parse_sets(sets));
  const auto& s = model.form.stats;
  std::printf("model %s: structurally sound\n", model.instance.model_name.c_str());
  std::printf("  components:                 %d\n", s.components);
  std::printf("  flat equations:             %d\n", s.raw_equations);
  std::printf("  flat unknowns:              %d\n", s.raw_unknowns);
  std::printf("  eliminated aliases:         %d\n", s.aliases);
  std::printf("  equations (after aliases):  %d\n", s.flat_equations);
  std::printf("  unknowns (after aliases):   %d\n", s.flat_unknowns);
  std::printf("  differentiated equations:   %d\n", s.differentiated_equations);
  std::printf("  dummy derivatives:          %d\n", s.dummy_derivatives);
  std::printf("  structural index:           %d\n", s.structural_index);
  std::printf("  states:                     %d\n", s.states);
  std::printf("  solved explicitly:          %d\n", s.eliminated);
  std::printf("  unknowns left for the solver: %zu\n", model.form.slots.size());
  std::printf("  BLT blocks:                 %d\n", s.blocks);
  std::printf("  largest algebraic loop:     %d\n", s.largest_algebraic_loop);
  for (const auto& note : model.form.notes) std::printf("note: %s\n", note.c_str());
  if (verbose) {
    std::printf("states and unknowns:\n");
    for (const auto& slot : model.form.slots)
      std::printf("  %s %s (start %s)\n", slot.differential ? "state    " : "algebraic", slot.name.c_str(),
                  symbolic::format_number(slot.start).c_str());
    std::printf("residual equations:\n");
    for (const auto& r : model.form.residuals)
      std::printf("  0 = %s    [%s]\n", symbolic::to_modelica(r.expr).c_str(),
                  model.form.describe(r.origin).c_str());
    if (model.form.slots.size() <= 40) {
      // Residuals against the solver's unknowns (y, or y' of a state).
      structure::BipartiteGraph graph;
      graph.num_variables = static_cast<int>(model.form.slots.size());
      symbolic::SymbolMap<int> column;
      for (std::size_t k = 0; k < model.form.slots.size(); ++k) {
        column[model.form.slots[k].symbol] = static_cast<int>(k);
        if (model.form.slots[k].differential) column[model.form.slots[k].derivative] = static_cast<int>(k);
      }
      for (const auto& r : model.form.residuals) {
        std::vector<int> vars;
        for (symbolic::SymbolId id : symbolic::symbols_of(r.expr))
          if (const int* c = column.find(id)) vars.push_back(*c);
        std::sort(vars.begin(), vars.end());
        vars.erase(std::unique(vars.begin(), vars.end()), vars.end());
        graph.add_equation(vars);
      }
      std::printf("incidence (residuals x unknowns, columns in the order above):\n%s",
                  structure::incidence_string(graph).c_str());
    }
    std::printf("initial conditions:\n");
    for (const auto& c : model.form.initial_conditions)
      std::printf("  0 = %s    [%s]\n", symbolic::to_modelica(c.residual).c_str(), c.description.c_str());
  }
  return 0;
}

}  // namespace causeway::tools
