#pragma once
// Blocks.Interfaces.DiscreteBlock / DiscreteSISO (MSL 4.0): a block sampled at
// startTime + k*samplePeriod, with the sample instants as sampleTrigger.
//
// MSL assigns the sampled output in `when sampleTrigger then ... end when`.
// The blocks here state the same thing as an equation on a discrete variable,
//   y = if sampleTrigger then <new value> else pre(y),
// which the engine evaluates at every event: sample() is true only at its own
// instants, so y changes there and holds its value at any other event. The
// form is kept wherever the new value does not depend on pre() of another
// discrete variable (an event iteration would move that pre()).
#include <string>

#include "core/common/error.hpp"
#include "core/model/component.hpp"
#include "domains/blocks/SISO.hpp"

namespace causeway::components::blocks {

class DiscreteSISO : public domains::blocks::SISO {
 public:
  DiscreteSISO() {
    samplePeriod = parameter("samplePeriod", "s", 0.1, "Sample period of component");
    startTime = parameter("startTime", "s", 0.0, "First sample time instant");
  }

 protected:
  // sample(startTime, samplePeriod)
  model::Expr sample_trigger() const {
    return model::Expr::create(symbolic::Op::Sample, {startTime, samplePeriod});
  }
  // The output y assigned at events only (Modelica: a Real assigned in a when
  // clause is discrete), starting from `start`.
  void make_output_discrete(const model::Expr& start) {
    model::Component* y_connector = find_child("y");
    if (!y_connector || y_connector->variables().size() != 1)
      internal_error("DiscreteSISO: no output connector y");
    model::Variable& value = *y_connector->variables().front();
    value.variability = model::Variability::Discrete;
    value.start = start;
  }

  model::Expr samplePeriod, startTime;
};

}  // namespace causeway::components::blocks
