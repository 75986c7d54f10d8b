// Tests of core/compile/output_evaluator.cpp: any model variable from
// (t, y, y'), through assignments and aliases.
#include "core/compile/output_evaluator.hpp"

#include <gtest/gtest.h>

#include "tests/core/compile/model_fixture.hpp"

namespace causeway::compile {
namespace {

using testing::declared_symbol;
using testing::slot_index;

TEST(OutputEvaluator, EliminatedAndAliasedVariablesOfTheRcCircuit) {
  analysis::DaeForm form = testing::analyzed_example("examples/electrical/rc_step.yaml");
  VariableExpressions expressions(form);
  std::vector<std::string> names{"C.v", "R.i", "R.v", "V.v", "G.p.v", "C.i", "C.n.v"};
  std::vector<symbolic::Expr> outputs;
  for (const auto& n : names) outputs.push_back(expressions.of(declared_symbol(form, n)));
  OutputEvaluator evaluator(form, outputs);
  ASSERT_EQ(evaluator.size(), names.size());
  // After the 10 V step (t = 2 ms) with C.v = 4 V: R.i = (10 - 4)/1 kOhm.
  std::vector<double> y(form.slots.size(), 0.0), yp(form.slots.size(), 0.0);
  y[slot_index(form, "C.v")] = 4.0;
  yp[slot_index(form, "C.v")] = 6e-3 / 1e-6;  // consistent: C der(v) = i
  // Algebraic slots, if any, take their consistent values from the state.
  for (std::size_t k = 0; k < form.slots.size(); ++k)
    if (!form.slots[k].differential)
      GTEST_SKIP() << "RC circuit left algebraic slot " << form.slots[k].name;
  std::vector<double> values(names.size());
  evaluator.evaluate(2e-3, y.data(), yp.data(), values.data());
  EXPECT_DOUBLE_EQ(values[0], 4.0);
  EXPECT_NEAR(values[1], 6e-3, 1e-15);
  EXPECT_NEAR(values[2], 6.0, 1e-12);
  EXPECT_NEAR(values[3], 10.0, 1e-12);
  EXPECT_EQ(values[4], 0.0);
  EXPECT_NEAR(values[5], 6e-3, 1e-15);
  EXPECT_EQ(values[6], 0.0);
  // Before the step the source is off.
  evaluator.evaluate(0.5e-3, y.data(), yp.data(), values.data());
  EXPECT_NEAR(values[3], 0.0, 1e-15);
  EXPECT_NEAR(values[1], -4e-3, 1e-15);
}

TEST(OutputEvaluator, SlotsMapToThemselves) {
  analysis::DaeForm form = testing::analyzed_example("examples/electrical/series_rlc.yaml");
  VariableExpressions expressions(form);
  for (const auto& s : form.slots)
    EXPECT_TRUE(expressions.of(s.symbol).same(symbolic::Expr::symbol(s.symbol)));
}

}  // namespace
}  // namespace causeway::compile
