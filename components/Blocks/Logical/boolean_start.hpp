#pragma once
// The start value of a discrete output connector's own value: MSL writes
// `initial equation pre(y) = pre_y_start`, which for a discrete variable is
// its start value (the value pre(y) has at initialization).
#include <string>

#include "core/common/error.hpp"
#include "core/model/component.hpp"

namespace causeway::components::blocks {

inline void set_output_start(model::Component& block, const std::string& output,
                             const symbolic::Expr& start) {
  model::Component* connector = block.find_child(output);
  if (!connector || connector->variables().size() != 1)
    internal_error("set_output_start: no signal connector " + output);
  connector->variables().front()->start = start;
}

}  // namespace causeway::components::blocks
