#include "components/Blocks/Sources/TimeTable.hpp"

#include "core/common/error.hpp"
#include "components/Blocks/Tables/table_block.hpp"
#include "core/model/registry.hpp"
#include "domains/blocks/RealSignal.hpp"

namespace causeway::components::blocks {

TimeTable::TimeTable() {
  y = connector<domains::blocks::RealOutput>("y").value;
  table = &matrix_parameter("table", "", {{0.0, 0.0}}, "Table matrix (time = first column, y = second column)");
  offset = parameter("offset", "", 0.0, "Offset of output signal");
  startTime = parameter("startTime", "s", 0.0, "Output = offset for time < startTime");
  timeScale = parameter("timeScale", "s", 1.0, "Time scale of first table column");
  shiftTime = add_parameter("shiftTime", "s", startTime, "Shift time of first table column").expr();
}

void TimeTable::configure(const model::ParameterEvaluator& value) {
  if (table->columns != 2 || table->rows == 0)
    throw ModelError("table must have two columns {time, y} and at least one row (it has " +
                         std::to_string(table->rows) + " x " + std::to_string(table->columns) + ")",
                     table->where.known() ? table->where : where(), path());
  if (!(value(timeScale) > 0)) throw ModelError("timeScale must be positive", where(), path());
  std::vector<double> time, values;
  for (std::size_t r = 0; r < table->rows; ++r) {
    time.push_back(value(table->at(r, 0)));
    values.push_back(value(table->at(r, 1)));
  }
  table1d_.emplace(time, values, symbolic::Smoothness::LinearSegments, symbolic::Extrapolation::LastTwoPoints,
                   "table", symbolic::TimeEvents::Always);
}

void TimeTable::equations(model::Equations& eq) const {
  if (!table1d_) return;  // not configured: no table yet
  symbolic::Table1D t1 = *table1d_;
  t1.rename(path() + ".table");
  int id = symbolic::register_table(std::move(t1));
  eq.add(y == time_table_output(id, offset, startTime, shiftTime, timeScale));
}

CAUSEWAY_COMPONENT(TimeTable, "Blocks.Sources.TimeTable",
                   "Generate a (possibly discontinuous) signal by linear interpolation in a table");

}  // namespace causeway::components::blocks
