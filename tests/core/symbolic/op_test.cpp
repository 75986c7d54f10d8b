// Tests of core/symbolic/op.cpp: arities, Modelica names, relation classes.
#include "core/symbolic/op.hpp"

#include <gtest/gtest.h>

namespace causeway::symbolic {
namespace {

TEST(Op, ArityOfLeavesUnaryBinaryAndIf) {
  EXPECT_EQ(arity(Op::Constant), 0);
  EXPECT_EQ(arity(Op::Time), 0);
  EXPECT_EQ(arity(Op::Initial), 0);
  EXPECT_EQ(arity(Op::Neg), 1);
  EXPECT_EQ(arity(Op::Sqrt), 1);
  EXPECT_EQ(arity(Op::Der), 1);
  EXPECT_EQ(arity(Op::Add), 2);
  EXPECT_EQ(arity(Op::Atan2), 2);
  EXPECT_EQ(arity(Op::Sample), 2);
  EXPECT_EQ(arity(Op::IfThenElse), 3);
}

TEST(Op, FunctionNamesAreModelicaNames) {
  EXPECT_EQ(function_name(Op::Sin), "sin");
  EXPECT_EQ(function_name(Op::Log10), "log10");
  EXPECT_EQ(function_name(Op::NoEvent), "noEvent");
  EXPECT_EQ(function_name(Op::Der), "der");
  EXPECT_TRUE(function_name(Op::Add).empty());
  EXPECT_TRUE(function_name(Op::Lt).empty());
}

TEST(Op, RelationsAreLtThroughNe) {
  for (Op op : {Op::Lt, Op::Le, Op::Gt, Op::Ge, Op::Eq, Op::Ne}) EXPECT_TRUE(is_relation(op));
  for (Op op : {Op::And, Op::Or, Op::Not, Op::Add, Op::IfThenElse, Op::Sign})
    EXPECT_FALSE(is_relation(op));
}

}  // namespace
}  // namespace causeway::symbolic
