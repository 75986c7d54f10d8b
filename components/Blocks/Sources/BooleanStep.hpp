#pragma once
// Blocks.Sources.BooleanStep: generate step signal of type Boolean (MSL 4.0).
//   connectors  y (BooleanOutput)
//   parameters  startTime [s] = 0    time instant of step start
//               startValue = false   output before startTime
//   equations   y = if time >= startTime then not startValue else startValue
//               (a time event at startTime)
#include "components/Blocks/Sources/boolean_source.hpp"

namespace causeway::components::blocks {

class BooleanStep : public BooleanSource {
 public:
  BooleanStep();
  void equations(model::Equations& eq) const override;

 private:
  model::Expr startTime, startValue;
};

}  // namespace causeway::components::blocks
