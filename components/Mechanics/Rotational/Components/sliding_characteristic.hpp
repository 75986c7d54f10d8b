#pragma once
// MSL's sliding friction characteristics of BearingFriction and Brake,
// tau_pos[:, 2] and mu_pos[:, 2]: rows [w, value] for w >= 0, extrapolated
// through the last two rows (one row: a constant). Brake interpolates
// linearly (Modelica.Math.Vectors.interpolate); BearingFriction with its
// `smoothness` choice (MSL 4.0's ExternalCombiTable1D, LinearSegments by default).
#include <optional>
#include <string>

#include "core/model/component.hpp"
#include "core/symbolic/interpolation.hpp"

namespace causeway::components::rotational {

// MSL's `parameter Blocks.Types.Smoothness smoothness = LinearSegments` of
// a friction table, declared in `owner` (1-based literal index, as Smoothness).
model::Expr smoothness_parameter(model::Component& owner, const std::string& description);
inline symbolic::Smoothness smoothness_of(const model::ParameterEvaluator& value,
                                          const model::Expr& smoothness) {
  return static_cast<symbolic::Smoothness>(static_cast<int>(value(smoothness)));
}

class SlidingCharacteristic {
 public:
  // Checks the table (two columns, w ascending from 0 or above) and keeps it.
  void configure(const model::ArrayParameter& table, const model::ParameterEvaluator& value,
                 const SourceLocation& where,
                 symbolic::Smoothness smoothness = symbolic::Smoothness::LinearSegments);
  // The table as an interpolation of the model, named `label` in listings.
  int register_table(const std::string& label) const;

 private:
  std::optional<symbolic::Table1D> table_;
};

}  // namespace causeway::components::rotational
