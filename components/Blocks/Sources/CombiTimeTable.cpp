#include "components/Blocks/Sources/CombiTimeTable.hpp"

#include "core/common/error.hpp"
#include "core/model/registry.hpp"

namespace causeway::components::blocks {

CombiTimeTable::CombiTimeTable() : TableBlock("LastTwoPoints") {
  timeScale = parameter("timeScale", "s", 1.0, "Time scale of first table column");
  offset = &vector_parameter("offset", "", {0.0}, "Offsets of output signals");
  startTime = parameter("startTime", "s", 0.0, "Output = offset for time < startTime");
  shiftTime = add_parameter("shiftTime", "s", startTime, "Shift time of first table column").expr();
  timeEvents = enumeration_parameter("timeEvents", {"Always", "AtDiscontinuities", "NoTimeEvents"}, "Always",
                                     "Time event handling of table interpolation");
}

void CombiTimeTable::configure(const model::ParameterEvaluator& value) {
  rows_ = table_rows(value);
  columns_used_ = output_columns(value, rows_[0].size());
  if (offset->size() != 1 && offset->size() != columns_used_.size())
    throw ModelError("offset has " + std::to_string(offset->size()) + " elements; give one, or one per output (" +
                         std::to_string(columns_used_.size()) + ")",
                     offset->where.known() ? offset->where : where(), path());
  if (!(value(timeScale) > 0)) throw ModelError("timeScale must be positive", where(), path());
  smoothness_value_ = smoothness(value);
  extrapolation_value_ = extrapolation(value);
  time_events_value_ = static_cast<symbolic::TimeEvents>(static_cast<int>(value(timeEvents)));
  y = declare_outputs(columns_used_.size());
}

void CombiTimeTable::equations(model::Equations& eq) const {
  std::vector<double> t;
  for (const auto& row : rows_) t.push_back(row[0]);
  model::Expr table_time = (symbolic::Expr::time() - shiftTime) / timeScale;
  model::Expr before_start = symbolic::less(symbolic::Expr::time(), startTime);
  for (std::size_t k = 0; k < y.size(); ++k) {
    std::vector<double> values;
    for (const auto& row : rows_) values.push_back(row[columns_used_[k] - 1]);
    int id = symbolic::register_table(symbolic::Table1D(t, values, smoothness_value_, extrapolation_value_,
                                                        column_label(columns_used_[k]), time_events_value_));
    const model::Expr& o = offset->size() == 1 ? (*offset)[0] : (*offset)[k];
    eq.add(y[k] == o + symbolic::if_then_else(before_start, 0.0, symbolic::table_lookup(id, table_time)));
  }
}

CAUSEWAY_COMPONENT(CombiTimeTable, "Blocks.Sources.CombiTimeTable",
                   "Table look-up with respect to time (matrix or CSV file), breakpoints as time events");

}  // namespace causeway::components::blocks
