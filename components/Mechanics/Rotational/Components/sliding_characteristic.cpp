#include "components/Mechanics/Rotational/Components/sliding_characteristic.hpp"

#include "core/common/error.hpp"

namespace causeway::components::rotational {

model::Expr smoothness_parameter(model::Component& owner, const std::string& description) {
  std::vector<std::string> literals{"LinearSegments",
                                    "ContinuousDerivative",
                                    "ConstantSegments",
                                    "MonotoneContinuousDerivative1",
                                    "MonotoneContinuousDerivative2",
                                    "ModifiedContinuousDerivative"};
  std::string text = description + " (";
  for (std::size_t k = 0; k < literals.size(); ++k) text += (k ? ", " : "") + literals[k];
  model::Parameter& p = owner.add_parameter("smoothness", "", model::Expr(1.0), text + ")");
  p.is_integer = true;
  p.literals = std::move(literals);
  return p.expr();
}

void SlidingCharacteristic::configure(const model::ArrayParameter& table,
                                      const model::ParameterEvaluator& value,
                                      const SourceLocation& where,
                                      symbolic::Smoothness smoothness) {
  const SourceLocation& at = table.where.known() ? table.where : where;
  if (!table.matrix || table.columns != 2 || table.rows == 0)
    throw ModelError(
        "'" + table.name +
            "' must be a table of rows [w, value] with two columns, e.g. [[0, 1], [10, 1.5]]",
        at);
  std::vector<double> w, v;
  for (std::size_t r = 0; r < table.rows; ++r) {
    w.push_back(value(table.at(r, 0)));
    v.push_back(value(table.at(r, 1)));
  }
  if (w[0] < 0)
    throw ModelError(
        "'" + table.name + "' is the characteristic for w >= 0: its first w must not be negative",
        at);
  table_.emplace(w, v, smoothness, symbolic::Extrapolation::LastTwoPoints, table.name);
}

int SlidingCharacteristic::register_table(const std::string& label) const {
  if (!table_) internal_error("SlidingCharacteristic: not configured");
  symbolic::Table1D copy = *table_;
  copy.rename(label);
  return symbolic::register_table(std::move(copy));
}

}  // namespace causeway::components::rotational
