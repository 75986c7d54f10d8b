#include "core/flatten/parameter_values.hpp"


#include "core/common/error.hpp"
#include "core/symbolic/analysis.hpp"
#include "core/symbolic/symbol_map.hpp"

namespace causeway::flatten {

void evaluate_parameters(std::vector<FlatParameter>& parameters) {
  symbolic::SymbolMap<std::size_t> index;
  for (std::size_t k = 0; k < parameters.size(); ++k) index[parameters[k].symbol] = k;
  enum class State { Pending, Active, Done };
  std::vector<State> state(parameters.size(), State::Pending);

  // Depth-first over bindings with an explicit stack; Active marks the path,
  // so meeting an Active parameter again is a cycle.
  for (std::size_t start = 0; start < parameters.size(); ++start) {
    if (state[start] == State::Done) continue;
    if (parameters[start].binding.is_constant()) {  // most are: nothing to wait for
      parameters[start].value = parameters[start].binding.value();
      state[start] = State::Done;
      continue;
    }
    std::vector<std::size_t> path{start};
    state[start] = State::Active;
    while (!path.empty()) {
      std::size_t k = path.back();
      bool waiting = false;
      for (symbolic::SymbolId s : symbolic::symbols_of(parameters[k].binding)) {
        const std::size_t* found = index.find(s);
        if (!found)
          throw ModelError("parameter '" + parameters[k].name + "' depends on '" +
                               symbolic::symbol_name(s) + "', which is not a parameter",
                           parameters[k].where);
        std::size_t d = *found;
        if (state[d] == State::Done) continue;
        if (state[d] == State::Active) {
          std::string cycle;
          for (std::size_t p : path) cycle += parameters[p].name + " -> ";
          throw ModelError("parameter bindings are circular: " + cycle + parameters[d].name,
                           parameters[k].where);
        }
        state[d] = State::Active;
        path.push_back(d);
        waiting = true;
        break;
      }
      if (waiting) continue;
      parameters[k].value = symbolic::evaluate(parameters[k].binding, [&](symbolic::SymbolId s) {
        return parameters[*index.find(s)].value;
      });
      state[k] = State::Done;
      path.pop_back();
    }
  }
}

}  // namespace causeway::flatten
