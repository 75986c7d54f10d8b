#include "core/model/default_values.hpp"

#include "core/common/error.hpp"
#include "core/symbolic/analysis.hpp"

namespace causeway::model {

void configure_with_defaults(Component& component) {
  int depth = 0;
  std::function<double(const Expr&)> value = [&](const Expr& e) {
    if (++depth > 1000) throw ModelError("the defaults of '" + component.type_name() + "' refer to each other");
    double v = symbolic::evaluate(e, [&](symbolic::SymbolId s) -> double {
      for (const auto& p : component.parameters())
        if (p->symbol == s) return value(p->binding);
      throw ModelError("'" + symbolic::symbol_name(s) + "' has no default");
    });
    --depth;
    return v;
  };
  component.configure(value);
}

}  // namespace causeway::model
