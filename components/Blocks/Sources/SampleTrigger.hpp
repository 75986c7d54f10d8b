#pragma once
// Blocks.Sources.SampleTrigger: generate sample trigger signal (MSL 4.0).
//   connectors  y (BooleanOutput)
//   parameters  period [s] = 0.1    sample period
//               startTime [s] = 0   time instant of first sample trigger
//   equations   y = sample(startTime, period)   (true only at the instants)
#include "components/Blocks/Sources/boolean_source.hpp"

namespace causeway::components::blocks {

class SampleTrigger : public BooleanSource {
 public:
  SampleTrigger() {
    period = parameter("period", "s", 0.1, "Sample period");
    startTime = parameter("startTime", "s", 0.0, "Time instant of first sample trigger");
  }
  void equations(model::Equations& eq) const override {
    eq.add(y == model::Expr::create(symbolic::Op::Sample, {startTime, period}));
  }

 private:
  model::Expr period, startTime;
};

}  // namespace causeway::components::blocks
