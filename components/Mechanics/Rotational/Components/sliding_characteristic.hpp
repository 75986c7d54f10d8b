#pragma once
// MSL's sliding friction characteristics of BearingFriction and Brake,
// tau_pos[:, 2] and mu_pos[:, 2]: rows [w, value] for w >= 0, interpolated
// linearly and extrapolated through the last two rows, as
// Modelica.Math.tempInterpol1 does (one row: a constant).
#include <optional>
#include <string>

#include "core/model/component.hpp"
#include "core/symbolic/interpolation.hpp"

namespace causeway::components::rotational {

class SlidingCharacteristic {
 public:
  // Checks the table (two columns, w ascending from 0 or above) and keeps it.
  void configure(const model::ArrayParameter& table, const model::ParameterEvaluator& value,
                 const SourceLocation& where);
  // The table as an interpolation of the model, named `label` in listings.
  int register_table(const std::string& label) const;

 private:
  std::optional<symbolic::Table1D> table_;
};

}  // namespace causeway::components::rotational
