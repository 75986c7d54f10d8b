#pragma once
// Blocks.Interfaces.SO / SISO: blocks with one output y (and one input u).
#include "core/model/component.hpp"
#include "domains/blocks/RealSignal.hpp"

namespace causeway::domains::blocks {

class SO : public model::Component {
 public:
  SO() : y(connector<RealOutput>("y").value) {}

 protected:
  model::Expr y;
};

class SISO : public model::Component {
 public:
  SISO() : u(connector<RealInput>("u").value), y(connector<RealOutput>("y").value) {}

 protected:
  model::Expr u, y;
};

}  // namespace causeway::domains::blocks
