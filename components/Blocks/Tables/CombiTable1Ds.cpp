#include "components/Blocks/Tables/CombiTable1Ds.hpp"

#include "core/model/registry.hpp"
#include "domains/blocks/RealSignal.hpp"

namespace causeway::components::blocks {

CombiTable1Ds::CombiTable1Ds() : TableBlock("LastTwoPoints") {
  u = connector<domains::blocks::RealInput>("u").value;
}

void CombiTable1Ds::configure(const model::ParameterEvaluator& value) {
  auto rows = table_rows(value);
  columns_used_ = output_columns(value, rows[0].size());
  tables_ = column_tables(rows, columns_used_, value, symbolic::TimeEvents::NoTimeEvents);
  y = declare_outputs(tables_.size());
}

void CombiTable1Ds::equations(model::Equations& eq) const {
  for (std::size_t k = 0; k < y.size(); ++k)
    eq.add(y[k] == symbolic::table_lookup(register_column(tables_[k], columns_used_[k]), u));
}

CAUSEWAY_COMPONENT(CombiTable1Ds, "Blocks.Tables.CombiTable1Ds",
                   "Table look-up in one dimension (matrix or CSV file) with one input and n outputs");

}  // namespace causeway::components::blocks
