#pragma once
// ElectricalMagnetic.Analog.Sources.StepCurrent: step current source (MSL 4.0).
//   connectors  p, n (Pin)
//   parameters  I         [A] = 1   height of the step
//               offset    [A] = 0   current offset
//               startTime [s] = 0   time of the step
//   variables   v [V], i [A] (OnePort)
//   equations   OnePort, and
//               i = offset + (if time < startTime then 0 else I)
#include "domains/electrical/OnePort.hpp"

namespace causeway::components::electrical {

class StepCurrent : public domains::electrical::OnePort {
 public:
  StepCurrent();
  void equations(model::Equations& eq) const override;

 private:
  model::Expr I, offset, startTime;
};

}  // namespace causeway::components::electrical
