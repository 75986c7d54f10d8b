#include "components/Blocks/Tables/CombiTable2Ds.hpp"

#include "core/common/error.hpp"
#include "core/model/registry.hpp"
#include "domains/blocks/RealSignal.hpp"

namespace causeway::components::blocks {

CombiTable2Ds::CombiTable2Ds() : TableBlock("LastTwoPoints") {
  u1 = connector<domains::blocks::RealInput>("u1").value;
  u2 = connector<domains::blocks::RealInput>("u2").value;
  y = connector<domains::blocks::RealOutput>("y").value;
}

void CombiTable2Ds::configure(const model::ParameterEvaluator& value) {
  auto rows = table_rows(value);
  if (rows.size() < 2 || rows[0].size() < 2)
    throw ModelError("a two-dimensional table needs the u2 grid in its first row, the u1 grid in its "
                     "first column and at least one value: at least 2 rows and 2 columns",
                     where(), path());
  std::vector<double> grid1, grid2(rows[0].begin() + 1, rows[0].end()), values;
  for (std::size_t r = 1; r < rows.size(); ++r) {
    grid1.push_back(rows[r][0]);
    values.insert(values.end(), rows[r].begin() + 1, rows[r].end());
  }
  table2d_.emplace(grid1, grid2, values, smoothness(value), extrapolation(value), "table");
}

void CombiTable2Ds::equations(model::Equations& eq) const {
  if (!table2d_) return;  // not configured: no table yet
  symbolic::Table2D table = *table2d_;
  std::string label = column_label(2);
  table.rename(label.substr(0, label.rfind('[')));
  eq.add(y == symbolic::table_lookup_2d(symbolic::register_table(std::move(table)), u1, u2));
}

CAUSEWAY_COMPONENT(CombiTable2Ds, "Blocks.Tables.CombiTable2Ds",
                   "Table look-up in two dimensions (matrix or CSV file) with two inputs and one output");

}  // namespace causeway::components::blocks
