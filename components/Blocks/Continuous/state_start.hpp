#pragma once
// MSL's `extends SISO(y(start = y_start))` for the Blocks.Continuous blocks
// whose output is their state: the output connector's value takes the start
// value (a guess; the initial equations of initType fix it, initialization.hpp).
#include "core/common/error.hpp"
#include "core/model/component.hpp"

namespace causeway::components::blocks {

inline void set_output_start(model::Component& block, const symbolic::Expr& start) {
  model::Component* output = block.find_child("y");
  model::Variable* value = output ? output->find_variable("") : nullptr;
  if (!value) internal_error("set_output_start: block has no output y");
  value->start = start;
}

}  // namespace causeway::components::blocks
