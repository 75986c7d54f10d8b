#pragma once
// Helpers shared by the mechanical components: the unit and description of a
// signal connector's value (an input force, an output speed), and Boolean
// parameters that select equations (MSL's `exact`), which must be literal.
#include <string>

#include "core/common/error.hpp"
#include "core/model/component.hpp"

namespace causeway::domains::mechanics {

// Gives the value of a RealInput/RealOutput its unit and description, and
// returns it: `f = describe_signal(connector<RealInput>("f"), "N", "...")`.
template <class Signal>
model::Expr describe_signal(Signal& signal, const std::string& unit,
                            const std::string& description) {
  model::Variable* value = signal.find_variable("");
  value->unit = unit;
  value->description = description;
  return signal.value;
}

// The value of a Boolean parameter that changes the equations themselves
// (Modelica evaluates such parameters at translation): it must be a literal
// true/false, not an expression over other parameters.
inline bool structural_boolean(const model::Parameter& parameter, const std::string& owner_path) {
  if (!parameter.binding.is_constant())
    throw ModelError("parameter '" + parameter.name +
                         "' selects the equations: give it as true or false, not an expression",
                     parameter.where, owner_path);
  return parameter.binding.value() != 0.0;
}

}  // namespace causeway::domains::mechanics
