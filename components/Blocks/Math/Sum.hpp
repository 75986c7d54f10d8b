#pragma once
// Blocks.Math.Sum: output the sum of the elements of the input vector (MSL 4.0).
//   connectors  u[1..nin] (RealInput), y (RealOutput)
//   parameters  nin       = 1           number of inputs (Integer)
//               k[nin]    = ones(nin)   optional sum coefficients
//   equations   y = k*u = k[1]*u[1] + ... + k[nin]*u[nin]
// The inputs are declared once nin is known (configure()); k, when given,
// must have nin elements.
#include <vector>

#include "domains/blocks/SISO.hpp"

namespace causeway::components::blocks {

class Sum : public domains::blocks::SO {
 public:
  Sum();
  void configure(const model::ParameterEvaluator& value) override;
  void equations(model::Equations& eq) const override;

 private:
  model::Expr nin;
  const model::ArrayParameter* k = nullptr;
  std::vector<model::Expr> u_, k_;  // nin of each
};

}  // namespace causeway::components::blocks
