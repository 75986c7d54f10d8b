#pragma once
// Blocks.Sources.TimeTable: a signal by linear interpolation in a table of
// (time, value) rows (MSL 4.0).
//   connectors  y (RealOutput)
//   parameters  table[:, 2]          rows {time, y}; a repeated time is a jump
//               offset = 0           offset of the output
//               startTime [s] = 0    y = offset for time < startTime
//               timeScale [s] = 1    time scale of the first column
//               shiftTime [s] = startTime  shift of the first column
//   equations   y = offset + (if time < startTime then 0
//                             else f((time - shiftTime)/timeScale))
//               f linear between rows, linear through the last two rows
//               beyond the table; every row is a time event.
#include <optional>

#include "core/model/component.hpp"
#include "core/symbolic/interpolation.hpp"

namespace causeway::components::blocks {

class TimeTable : public model::Component {
 public:
  TimeTable();
  void configure(const model::ParameterEvaluator& value) override;
  void equations(model::Equations& eq) const override;

 private:
  model::Expr y, offset, startTime, timeScale, shiftTime;
  const model::ArrayParameter* table = nullptr;
  std::optional<symbolic::Table1D> table1d_;  // checked in configure(), registered by equations()
};

}  // namespace causeway::components::blocks
