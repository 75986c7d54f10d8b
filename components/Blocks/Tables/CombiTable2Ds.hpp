#pragma once
// Blocks.Tables.CombiTable2Ds: table look-up in two dimensions, two inputs
// and one output (MSL 4.0).
//   connectors  u1, u2 (RealInput), y (RealOutput)
//   parameters  the table parameters of table_block.hpp (smoothness
//               LinearSegments or ConstantSegments); extrapolation default
//               LastTwoPoints. table[1, 2:end] is the u2 grid, table[2:end, 1]
//               the u1 grid, table[2:end, 2:end] the values; table[1, 1] is
//               not used.
//   equations   y = f(u1, u2), bilinear in each grid cell
#include <optional>

#include "components/Blocks/Tables/table_block.hpp"

namespace causeway::components::blocks {

class CombiTable2Ds : public TableBlock {
 public:
  CombiTable2Ds();
  void configure(const model::ParameterEvaluator& value) override;
  void equations(model::Equations& eq) const override;

 private:
  model::Expr u1, u2, y;
  std::optional<symbolic::Table2D> table2d_;  // checked in configure(), registered by equations()
};

}  // namespace causeway::components::blocks
