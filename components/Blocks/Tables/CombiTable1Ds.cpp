#include "components/Blocks/Tables/CombiTable1Ds.hpp"

#include "core/model/registry.hpp"
#include "domains/blocks/RealSignal.hpp"

namespace causeway::components::blocks {

CombiTable1Ds::CombiTable1Ds() : TableBlock("LastTwoPoints") {
  u = connector<domains::blocks::RealInput>("u").value;
}

void CombiTable1Ds::configure(const model::ParameterEvaluator& value) {
  rows_ = table_rows(value);
  columns_used_ = output_columns(value, rows_[0].size());
  smoothness_value_ = smoothness(value);
  extrapolation_value_ = extrapolation(value);
  y = declare_outputs(columns_used_.size());
}

void CombiTable1Ds::equations(model::Equations& eq) const {
  std::vector<double> x;
  for (const auto& row : rows_) x.push_back(row[0]);
  for (std::size_t k = 0; k < y.size(); ++k) {
    std::vector<double> values;
    for (const auto& row : rows_) values.push_back(row[columns_used_[k] - 1]);
    int id = symbolic::register_table(symbolic::Table1D(x, values, smoothness_value_, extrapolation_value_,
                                                        column_label(columns_used_[k])));
    eq.add(y[k] == symbolic::table_lookup(id, u));
  }
}

CAUSEWAY_COMPONENT(CombiTable1Ds, "Blocks.Tables.CombiTable1Ds",
                   "Table look-up in one dimension (matrix or CSV file) with one input and n outputs");

}  // namespace causeway::components::blocks
