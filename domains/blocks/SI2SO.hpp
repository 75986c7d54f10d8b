#pragma once
// Blocks.Interfaces.SI2SO: block with two real inputs u1, u2 and one real output y.
#include "core/model/component.hpp"
#include "domains/blocks/RealSignal.hpp"

namespace causeway::domains::blocks {

class SI2SO : public model::Component {
 public:
  SI2SO()
      : u1(connector<RealInput>("u1").value),
        u2(connector<RealInput>("u2").value),
        y(connector<RealOutput>("y").value) {}

 protected:
  model::Expr u1, u2, y;
};

}  // namespace causeway::domains::blocks
