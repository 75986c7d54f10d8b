#pragma once
// Blocks.Interfaces.partialBooleanSource (MSL 4.0): one Boolean output y.
#include "core/model/component.hpp"
#include "domains/blocks/BooleanSignal.hpp"

namespace causeway::components::blocks {

class BooleanSource : public model::Component {
 public:
  BooleanSource() : y(connector<domains::blocks::BooleanOutput>("y").value) {}

 protected:
  model::Expr y;
};

}  // namespace causeway::components::blocks
