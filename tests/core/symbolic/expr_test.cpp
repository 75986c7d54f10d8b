// Tests of core/symbolic/expr.cpp: hash-consing, constant folding and the
// light simplifications Expr::create applies.
#include "core/symbolic/expr.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace causeway::symbolic {
namespace {

Expr fresh(const char* name) { return Expr::symbol(new_symbol(name)); }

TEST(Expr, StructurallyEqualExpressionsAreTheSameNode) {
  Expr x = fresh("x"), y = fresh("y");
  Expr first = 2.0 * sin(x) + exp(y / x);
  Expr second = 2.0 * sin(x) + exp(y / x);
  EXPECT_TRUE(first.same(second));
  EXPECT_EQ(first.node(), second.node());
  EXPECT_EQ(first.hash(), second.hash());
  EXPECT_TRUE(Expr::symbol(x.symbol_id()).same(x));
  EXPECT_TRUE(Expr(2.5).same(Expr::constant(2.5)));
  EXPECT_TRUE(Expr::time().same(Expr::time()));
}

TEST(Expr, DifferentStructureGivesDifferentNodes) {
  Expr x = fresh("x"), y = fresh("y");
  EXPECT_FALSE((x + y).same(y + x));  // no reordering of sums
  EXPECT_FALSE((x - y).same(y - x));
  EXPECT_FALSE(x.same(y));
  EXPECT_FALSE(sin(x).same(cos(x)));
  // 0.0 and -0.0 are distinct constants (bitwise interning).
  EXPECT_FALSE(Expr(0.0).same(Expr(-0.0)));
}

// The intern table files a node under its newest argument. One argument
// shared by many thousands of nodes overflows that home into the hashed part
// of the table, and the table grows several times on the way: every node
// must still be found again, and none confused with another.
TEST(Expr, NodesSharingTheirNewestArgumentAreAllFoundAgain) {
  Expr hot = fresh("hot");
  std::vector<Expr> parents, leaves;
  for (int k = 0; k < 200000; ++k) leaves.push_back(fresh("leaf"));
  Expr newest = sin(hot);  // newer than every leaf: the newest argument of all
  for (int k = 0; k < 200000; ++k) parents.push_back(leaves[k] * newest);
  for (int k = 0; k < 200000; ++k) parents.push_back(Expr(k + 0.5) + newest);
  for (int k = 0; k < 200000; ++k) {
    EXPECT_TRUE((leaves[k] * newest).same(parents[k])) << k;
    EXPECT_TRUE((Expr(k + 0.5) + newest).same(parents[200000 + k])) << k;
  }
  EXPECT_FALSE((leaves[0] * newest).same(parents[1]));
  EXPECT_FALSE((newest * leaves[0]).same(parents[0]));
}

TEST(Expr, SymbolsWithTheSameNameAreStillDistinct) {
  Expr a = fresh("same"), b = fresh("same");
  EXPECT_FALSE(a.same(b));
  EXPECT_EQ(symbol_name(a.symbol_id()), "same");
  rename_symbol(b.symbol_id(), "other");
  EXPECT_EQ(symbol_name(b.symbol_id()), "other");
  EXPECT_EQ(b.symbol_id() + 1, new_symbol("next"));  // ids are dense
  EXPECT_GE(symbol_count(), b.symbol_id() + 2u);
}

TEST(Expr, AccessorsDescribeTheNode) {
  Expr x = fresh("x");
  Expr e = atan2(x, 3.0);
  EXPECT_EQ(e.op(), Op::Atan2);
  ASSERT_EQ(e.arity(), 2u);
  EXPECT_TRUE(e.arg(0).same(x));
  EXPECT_TRUE(e.arg(1).is_constant(3.0));
  EXPECT_EQ(e.args().size(), 2u);
  EXPECT_TRUE(x.is_symbol());
  EXPECT_EQ(Expr().value(), 0.0);
  EXPECT_EQ(Expr(7).value(), 7.0);
}

TEST(Expr, ConstantsFold) {
  EXPECT_TRUE((Expr(2.0) + Expr(3.0)).is_constant(5.0));
  EXPECT_TRUE((Expr(2.0) * Expr(3.0) - Expr(1.0)).is_constant(5.0));
  EXPECT_TRUE(pow(Expr(2.0), Expr(10.0)).is_constant(1024.0));
  EXPECT_DOUBLE_EQ(sin(Expr(0.5)).value(), std::sin(0.5));
  EXPECT_DOUBLE_EQ(atan2(Expr(1.0), Expr(-1.0)).value(), std::atan2(1.0, -1.0));
  EXPECT_TRUE(less(Expr(1.0), Expr(2.0)).is_constant(1.0));
  EXPECT_TRUE(greater_equal(Expr(1.0), Expr(2.0)).is_constant(0.0));
  EXPECT_TRUE(max(Expr(-1.0), Expr(4.0)).is_constant(4.0));
  EXPECT_TRUE(Expr::create(Op::Mod, {Expr(-7.0), Expr(3.0)}).is_constant(2.0));   // floor semantics
  EXPECT_TRUE(Expr::create(Op::Rem, {Expr(-7.0), Expr(3.0)}).is_constant(-1.0));  // trunc semantics
  // Folding reaches through a tree built from constants only.
  Expr x = fresh("x");
  EXPECT_TRUE((x * 0.0 + sqrt(Expr(16.0))).is_constant(4.0));
}

TEST(Expr, DerAndPreOfConstantsAreNotFolded) {
  // They have no value of their own; a later stage gives them meaning.
  EXPECT_EQ(der(Expr(1.0)).op(), Op::Der);
  EXPECT_EQ(pre(Expr(1.0)).op(), Op::Pre);
}

TEST(Expr, AdditiveIdentities) {
  Expr x = fresh("x"), y = fresh("y");
  EXPECT_TRUE((x + 0.0).same(x));
  EXPECT_TRUE((Expr(0.0) + x).same(x));
  EXPECT_TRUE((x - 0.0).same(x));
  EXPECT_TRUE((Expr(0.0) - x).same(-x));
  EXPECT_TRUE((x - x).is_constant(0.0));
  EXPECT_TRUE((x + (-y)).same(x - y));
  EXPECT_TRUE((x - (-y)).same(x + y));
}

TEST(Expr, NegatedTermPlusItselfIsZero) {
  // x - x folds to 0, so -x + x should as well: alias substitution turns a
  // redundant Kirchhoff law a + b = 0 (with a = -b) into exactly this shape.
  Expr x = fresh("x"), y = fresh("y");
  Expr sum = -x + x;
  if (!sum.is_constant(0.0))
    ADD_FAILURE() << "Expr::create does not fold -x + x (expr.cpp simplify(), Op::Add handles "
                    "only a Neg on the right); got op "
                 << static_cast<int>(sum.op());
  EXPECT_TRUE((-x + y).same(y - x));
}

TEST(Expr, MultiplicativeIdentities) {
  Expr x = fresh("x");
  EXPECT_TRUE((x * 1.0).same(x));
  EXPECT_TRUE((Expr(1.0) * x).same(x));
  EXPECT_TRUE((Expr(0.0) * x).is_constant(0.0));
  EXPECT_TRUE((x * 0.0).is_constant(0.0));
  EXPECT_TRUE((x * -1.0).same(-x));
  EXPECT_TRUE((Expr(-1.0) * x).same(-x));
  EXPECT_TRUE((x / 1.0).same(x));
  EXPECT_TRUE((x / -1.0).same(-x));
  EXPECT_TRUE((Expr(0.0) / x).is_constant(0.0));
  // Constants go to the left, so both spellings are one node.
  EXPECT_TRUE((x * 2.0).same(2.0 * x));
  EXPECT_TRUE((x * 2.0).arg(0).is_constant(2.0));
}

TEST(Expr, NegationAndPowers) {
  Expr x = fresh("x");
  EXPECT_TRUE((-(-x)).same(x));
  EXPECT_EQ((-x).op(), Op::Neg);
  EXPECT_TRUE(pow(x, 1.0).same(x));
  EXPECT_TRUE(pow(x, 0.0).is_constant(1.0));
  EXPECT_EQ(pow(x, 2.0).op(), Op::Pow);
}

TEST(Expr, IfWithConstantConditionPicksABranch) {
  Expr x = fresh("x"), y = fresh("y");
  EXPECT_TRUE(if_then_else(1.0, x, y).same(x));
  EXPECT_TRUE(if_then_else(0.0, x, y).same(y));
  EXPECT_TRUE(if_then_else(less(Expr(3.0), Expr(2.0)), x, y).same(y));
  // Equal branches make the condition irrelevant.
  EXPECT_TRUE(if_then_else(greater(x, y), sin(x), sin(x)).same(sin(x)));
  Expr kept = if_then_else(greater(x, y), x, y);
  EXPECT_EQ(kept.op(), Op::IfThenElse);
  EXPECT_EQ(kept.arg(0).op(), Op::Gt);
}

TEST(Expr, NoEventOfALeafIsTheLeaf) {
  Expr x = fresh("x");
  EXPECT_TRUE(no_event(x).same(x));
  EXPECT_TRUE(no_event(Expr(2.0)).is_constant(2.0));
  EXPECT_EQ(no_event(greater(x, 0.0)).op(), Op::NoEvent);
}

TEST(Expr, CreateRejectsWrongArityAndLeaves) {
  Expr x = fresh("x");
  EXPECT_THROW(Expr::create(Op::Sin, {x, x}), std::logic_error);
  EXPECT_THROW(Expr::create(Op::Add, {x}), std::logic_error);
  EXPECT_THROW(Expr::create(Op::Constant, {}), std::logic_error);
  EXPECT_THROW(Expr::symbol(static_cast<SymbolId>(symbol_count() + 10)), std::logic_error);
}

}  // namespace
}  // namespace causeway::symbolic
