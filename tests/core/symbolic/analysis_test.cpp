// Tests of core/symbolic/analysis.cpp: symbol queries, rewrite, substitute, evaluate.
#include "core/symbolic/analysis.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/common/error.hpp"

namespace causeway::symbolic {
namespace {

class SymbolicAnalysis : public ::testing::Test {
 protected:
  SymbolId xs = new_symbol("x"), ys = new_symbol("y"), zs = new_symbol("z");
  Expr x = Expr::symbol(xs), y = Expr::symbol(ys), z = Expr::symbol(zs);
  double value(SymbolId s) const { return s == xs ? 0.7 : s == ys ? -1.3 : 2.0; }
  std::function<double(SymbolId)> values() const {
    return [this](SymbolId s) { return value(s); };
  }
};

TEST_F(SymbolicAnalysis, SymbolsAscendingByIdWithoutRepeats) {
  Expr e = y * sin(x) + z / x + y;
  EXPECT_EQ(symbols_of(e), (std::vector<SymbolId>{xs, ys, zs}));
  EXPECT_TRUE(depends_on(e, xs));
  EXPECT_FALSE(depends_on(e, new_symbol("w")));
  EXPECT_FALSE(depends_on(sin(x), zs));
  EXPECT_TRUE(symbols_of(Expr(3.0) + Expr::time()).empty());
}

TEST_F(SymbolicAnalysis, ContainsOp) {
  Expr e = der(x) + pre(y) * 2.0;
  EXPECT_TRUE(contains_op(e, Op::Der));
  EXPECT_TRUE(contains_op(e, Op::Pre));
  EXPECT_TRUE(contains_op(e, Op::Mul));
  EXPECT_FALSE(contains_op(e, Op::Sin));
  EXPECT_FALSE(contains_op(e, Op::Time));
}

TEST_F(SymbolicAnalysis, SubstituteReplacesSymbolsAndRefolds) {
  Expr e = x * y + sin(x);
  Expr r = substitute(e, {{xs, Expr(0.0)}});
  EXPECT_TRUE(r.is_constant(0.0));  // 0*y + sin(0) folds away completely
  Expr s = substitute(e, {{ys, z + 1.0}});
  EXPECT_TRUE(s.same(x * (z + 1.0) + sin(x)));
  // Replacement values are not substituted again (y → x, x → y swaps).
  Expr swapped = substitute(x - 2.0 * y, {{xs, y}, {ys, x}});
  EXPECT_TRUE(swapped.same(y - 2.0 * x));
  // Nothing to replace: the same node comes back.
  EXPECT_TRUE(substitute(e, {{zs, Expr(1.0)}}).same(e));
}

TEST_F(SymbolicAnalysis, RewriteSeesArgumentsAlreadyRewritten) {
  // Replace every sin by cos, bottom-up: sin(sin(x)) → cos(cos(x)).
  Expr e = sin(sin(x)) + y;
  Expr r = rewrite(e, [](const Expr& n) -> std::optional<Expr> {
    if (n.op() == Op::Sin) return cos(n.arg(0));
    return std::nullopt;
  });
  EXPECT_TRUE(r.same(cos(cos(x)) + y));
  // The identity rule rebuilds nothing.
  EXPECT_TRUE(rewrite(e, [](const Expr&) { return std::optional<Expr>(); }).same(e));
}

TEST_F(SymbolicAnalysis, RewriteOfDeepChainIsIterative) {
  Expr chain = x;
  for (int k = 0; k < 100000; ++k) chain = chain + y;
  Expr r = substitute(chain, {{ys, Expr(1.0)}});
  EXPECT_DOUBLE_EQ(evaluate(r, values()), 0.7 + 100000.0);
}

TEST_F(SymbolicAnalysis, EvaluateArithmeticFunctionsAndTime) {
  Expr e = x * y + exp(z) / sqrt(z) - Expr::time() * 3.0;
  double expected = 0.7 * -1.3 + std::exp(2.0) / std::sqrt(2.0) - 0.25 * 3.0;
  EXPECT_DOUBLE_EQ(evaluate(e, values(), 0.25), expected);
  EXPECT_DOUBLE_EQ(evaluate(atan2(y, x), values()), std::atan2(-1.3, 0.7));
  EXPECT_DOUBLE_EQ(evaluate(pow(z, x), values()), std::pow(2.0, 0.7));
}

TEST_F(SymbolicAnalysis, EvaluateRelationsLogicAndIf) {
  EXPECT_EQ(evaluate(less(y, x), values()), 1.0);
  EXPECT_EQ(evaluate(greater(y, x), values()), 0.0);
  Expr e = if_then_else(greater(x, 0.0), x * 10.0, y);
  EXPECT_DOUBLE_EQ(evaluate(e, values()), 7.0);
  Expr both = Expr::create(Op::And, {less(y, 0.0), greater(z, 1.0)});
  EXPECT_EQ(evaluate(both, values()), 1.0);
  EXPECT_EQ(evaluate(Expr::create(Op::Not, {both}), values()), 0.0);
  EXPECT_DOUBLE_EQ(evaluate(Expr::create(Op::Mod, {y, x}), values()),
                   -1.3 - std::floor(-1.3 / 0.7) * 0.7);
  EXPECT_EQ(evaluate(Expr::create(Op::Initial, {}), values()), 0.0);
}

TEST_F(SymbolicAnalysis, EvaluatingDerIsAModelError) {
  EXPECT_THROW(evaluate(der(x) + 1.0, values()), ModelError);
}

}  // namespace
}  // namespace causeway::symbolic
