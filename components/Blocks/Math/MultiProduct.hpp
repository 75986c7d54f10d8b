#pragma once
// Blocks.Math.MultiProduct: product of Reals, y = u[1]*u[2]* ... *u[nu] (MSL 4.0).
//   connectors  u[1..nu] (RealInput), y (RealOutput)
//   parameters  nu = 0   number of input connections (Integer)
//   equations   y = if nu > 0 then u[1]*...*u[nu] else 0
// The inputs are declared once nu is known (configure()).
#include <vector>

#include "domains/blocks/SISO.hpp"

namespace causeway::components::blocks {

class MultiProduct : public domains::blocks::SO {
 public:
  MultiProduct();
  void configure(const model::ParameterEvaluator& value) override;
  void equations(model::Equations& eq) const override;

 private:
  model::Expr nu;
  std::vector<model::Expr> u_;
};

}  // namespace causeway::components::blocks
