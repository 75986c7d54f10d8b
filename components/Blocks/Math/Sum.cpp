#include "components/Blocks/Math/Sum.hpp"

#include <string>

#include "core/common/error.hpp"
#include "core/model/registry.hpp"

namespace causeway::components::blocks {

Sum::Sum() {
  nin = integer_parameter("nin", 1, "Number of inputs");
  k = &vector_parameter("k", "", {1.0}, "Optional: sum coefficients");
}

void Sum::configure(const model::ParameterEvaluator& value) {
  const double count = value(nin);
  if (!(count >= 0) || count != static_cast<double>(static_cast<long>(count)))
    throw ModelError("nin = " + std::to_string(count) + " must be a non-negative integer", where(),
                     path());
  const auto n = static_cast<std::size_t>(count);
  // k = ones(nin) unless given (then with nin elements); the declared default
  // {1} is ones(1).
  const bool use_k = k->size() == n;
  if (!use_k && k->where.known())
    throw ModelError("k has " + std::to_string(k->size()) +
                         " elements but nin = " + std::to_string(n) + " (give nin with k)",
                     k->where, path());
  for (std::size_t i = 1; i <= n; ++i) {
    u_.push_back(connector<domains::blocks::RealInput>("u[" + std::to_string(i) + "]").value);
    k_.push_back(use_k ? (*k)[i - 1] : model::Expr(1.0));
  }
}

void Sum::equations(model::Equations& eq) const {
  model::Expr sum = 0.0;
  for (std::size_t i = 0; i < u_.size(); ++i) sum = sum + k_[i] * u_[i];
  eq.add(y == sum);
}

CAUSEWAY_COMPONENT(Sum, "Blocks.Math.Sum",
                   "Output the sum of the elements of the input vector: y = k*u (u[1..nin])");

}  // namespace causeway::components::blocks
