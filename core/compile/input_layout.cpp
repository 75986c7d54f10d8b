#include "core/compile/input_layout.hpp"

namespace causeway::compile {

InputLayout::InputLayout(const analysis::DaeForm& form)
    : slots(static_cast<std::uint32_t>(form.slots.size())),
      parameters(static_cast<std::uint32_t>(form.parameters.size())) {
  std::vector<symbolic::SymbolId> discrete_symbols = form.hybrid.discrete_symbols();
  discretes = static_cast<std::uint32_t>(discrete_symbols.size());
  for (std::uint32_t k = 0; k < discretes; ++k) index[discrete_symbols[k]] = discrete(k);
  for (std::uint32_t k = 0; k < slots; ++k) {
    index[form.slots[k].symbol] = y(k);
    if (form.slots[k].differential) index[form.slots[k].derivative] = yp(k);
  }
  for (std::uint32_t k = 0; k < parameters; ++k) index[form.parameters[k].symbol] = parameter(k);
}

void InputLayout::write_discretes(const double* values, double* memory) const {
  for (std::uint32_t k = 0; k < discretes; ++k) memory[discrete(k)] = values[k];
}

void InputLayout::write_parameters(const analysis::DaeForm& form, double* memory) const {
  for (std::uint32_t k = 0; k < parameters; ++k) memory[parameter(k)] = form.parameters[k].value;
}

}  // namespace causeway::compile
