#pragma once
// Bases of the Blocks.Logical blocks (MSL 4.0 Blocks.Interfaces.partial*):
// Real or Boolean inputs, one Boolean output y. Boolean values are 1/0.
#include "core/model/component.hpp"
#include "domains/blocks/BooleanSignal.hpp"
#include "domains/blocks/RealSignal.hpp"

namespace causeway::components::blocks {

// partialBooleanComparison: u1, u2 (RealInput), y (BooleanOutput).
class RealComparison : public model::Component {
 public:
  RealComparison()
      : u1(connector<domains::blocks::RealInput>("u1").value),
        u2(connector<domains::blocks::RealInput>("u2").value),
        y(connector<domains::blocks::BooleanOutput>("y").value) {}

 protected:
  model::Expr u1, u2, y;
};

// partialBooleanThresholdComparison: u (RealInput), y (BooleanOutput), threshold.
class ThresholdComparison : public model::Component {
 public:
  ThresholdComparison()
      : u(connector<domains::blocks::RealInput>("u").value),
        y(connector<domains::blocks::BooleanOutput>("y").value) {
    threshold = parameter("threshold", "", 0.0, "Comparison with respect to threshold");
  }

 protected:
  model::Expr u, y, threshold;
};

// partialBooleanSISO: u, y (Boolean).
class BooleanSISO : public model::Component {
 public:
  BooleanSISO()
      : u(connector<domains::blocks::BooleanInput>("u").value),
        y(connector<domains::blocks::BooleanOutput>("y").value) {}

 protected:
  model::Expr u, y;
};

// partialBooleanSI2SO: u1, u2, y (Boolean).
class BooleanSI2SO : public model::Component {
 public:
  BooleanSI2SO()
      : u1(connector<domains::blocks::BooleanInput>("u1").value),
        u2(connector<domains::blocks::BooleanInput>("u2").value),
        y(connector<domains::blocks::BooleanOutput>("y").value) {}

 protected:
  model::Expr u1, u2, y;
};

}  // namespace causeway::components::blocks
