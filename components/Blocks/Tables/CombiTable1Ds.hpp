#pragma once
// Blocks.Tables.CombiTable1Ds: table look-up in one dimension, one input and
// n outputs (MSL 4.0).
//   connectors  u (RealInput), y[1..n] (RealOutput), n = size(columns)
//   parameters  the table parameters of table_block.hpp; extrapolation
//               default LastTwoPoints
//   equations   y[i] = f_i(u), f_i interpolating column columns[i] of the
//               table over its first column; no events (as in MSL), the
//               derivative of f_i is analytic.
#include "components/Blocks/Tables/table_block.hpp"

namespace causeway::components::blocks {

class CombiTable1Ds : public TableBlock {
 public:
  CombiTable1Ds();
  void configure(const model::ParameterEvaluator& value) override;
  void equations(model::Equations& eq) const override;

 private:
  model::Expr u;
  std::vector<model::Expr> y;
  std::vector<symbolic::Table1D> tables_;  // checked in configure(), registered by equations()
  std::vector<std::size_t> columns_used_;
};

}  // namespace causeway::components::blocks
