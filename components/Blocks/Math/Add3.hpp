#pragma once
// Blocks.Math.Add3: output the sum of the three inputs (MSL 4.0).
//   connectors  u1, u2, u3 (RealInput), y (RealOutput)
//   parameters  k1 = +1   gain of input signal 1
//               k2 = +1   gain of input signal 2
//               k3 = +1   gain of input signal 3
//   equations   y = k1*u1 + k2*u2 + k3*u3
#include "domains/blocks/SISO.hpp"

namespace causeway::components::blocks {

class Add3 : public domains::blocks::SO {
 public:
  Add3()
      : u1(connector<domains::blocks::RealInput>("u1").value),
        u2(connector<domains::blocks::RealInput>("u2").value),
        u3(connector<domains::blocks::RealInput>("u3").value) {
    k1 = parameter("k1", "", 1.0, "Gain of input signal 1");
    k2 = parameter("k2", "", 1.0, "Gain of input signal 2");
    k3 = parameter("k3", "", 1.0, "Gain of input signal 3");
  }
  void equations(model::Equations& eq) const override { eq.add(y == k1 * u1 + k2 * u2 + k3 * u3); }

 private:
  model::Expr u1, u2, u3;
  model::Expr k1, k2, k3;
};

}  // namespace causeway::components::blocks
