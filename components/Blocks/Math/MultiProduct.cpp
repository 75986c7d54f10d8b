#include "components/Blocks/Math/MultiProduct.hpp"

#include <string>

#include "core/common/error.hpp"
#include "core/model/registry.hpp"

namespace causeway::components::blocks {

MultiProduct::MultiProduct() { nu = integer_parameter("nu", 0, "Number of input connections"); }

void MultiProduct::configure(const model::ParameterEvaluator& value) {
  const double count = value(nu);
  if (!(count >= 0) || count != static_cast<double>(static_cast<long>(count)))
    throw ModelError("nu = " + std::to_string(count) + " must be a non-negative integer", where(),
                     path());
  for (long i = 1; i <= static_cast<long>(count); ++i)
    u_.push_back(connector<domains::blocks::RealInput>("u[" + std::to_string(i) + "]").value);
}

void MultiProduct::equations(model::Equations& eq) const {
  if (u_.empty()) {
    eq.add(y == 0.0);
    return;
  }
  model::Expr product = u_[0];
  for (std::size_t i = 1; i < u_.size(); ++i) product = product * u_[i];
  eq.add(y == product);
}

CAUSEWAY_COMPONENT(MultiProduct, "Blocks.Math.MultiProduct",
                   "Product of Reals: y = u[1]*u[2]* ... *u[nu] (0 without inputs)");

}  // namespace causeway::components::blocks
