// Tests of core/symbolic/print.cpp: Modelica text with the fewest parentheses
// precedence allows, and numbers that read back as the same double.
#include "core/symbolic/print.hpp"

#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace causeway::symbolic {
namespace {

class Print : public ::testing::Test {
 protected:
  Expr a = Expr::symbol(new_symbol("a")), b = Expr::symbol(new_symbol("b"));
  Expr c = Expr::symbol(new_symbol("c")), x = Expr::symbol(new_symbol("x"));
};

TEST_F(Print, AdditiveAssociativity) {
  EXPECT_EQ(to_modelica(a - (b - c)), "a - (b - c)");
  EXPECT_EQ(to_modelica((a - b) - c), "a - b - c");
  EXPECT_EQ(to_modelica(a + (b + c)), "a + b + c");  // same value: no parentheses needed
  EXPECT_EQ(to_modelica(a - (b + c)), "a - (b + c)");
}

TEST_F(Print, MultiplicativeAssociativityAndPrecedence) {
  EXPECT_EQ(to_modelica(a / (b * c)), "a/(b*c)");
  EXPECT_EQ(to_modelica((a / b) * c), "a/b*c");
  EXPECT_EQ(to_modelica(a / (b / c)), "a/(b/c)");
  EXPECT_EQ(to_modelica(a * (b + c)), "a*(b + c)");
  EXPECT_EQ(to_modelica(a * b + c), "a*b + c");
  EXPECT_EQ(to_modelica((a + b) / c), "(a + b)/c");
}

TEST_F(Print, PowersAndUnaryMinus) {
  EXPECT_EQ(to_modelica(-pow(x, 2.0)), "-x^2");
  EXPECT_EQ(to_modelica(pow(-x, 2.0)), "(-x)^2");
  EXPECT_EQ(to_modelica(pow(pow(a, b), c)), "(a^b)^c");
  EXPECT_EQ(to_modelica(pow(a + b, 2.0)), "(a + b)^2");
  EXPECT_EQ(to_modelica(pow(x, -2.0)), "x^(-2)");
  EXPECT_EQ(to_modelica(pow(Expr(-2.0), x)), "(-2)^x");
  EXPECT_EQ(to_modelica(-(a + b)), "-(a + b)");
  EXPECT_EQ(to_modelica(-x), "-x");
}

TEST_F(Print, UnaryMinusInsideAProductOrDifferenceIsParenthesized) {
  // Modelica's grammar (spec 3.5, B.2.7) allows a sign only at the start of an
  // arithmetic expression: "a*-b" and "a - -2" are syntax errors there.
  std::string product = to_modelica(a * -b);
  std::string difference = to_modelica(a - Expr(-2.0));
  if (product != "a*(-b)" || difference != "a - (-2)")
    ADD_FAILURE() << "to_modelica prints unary minus without parentheses: '" << product
                 << "', '" << difference << "' (print.cpp: kUnary ranks above kMultiplicative)";
  EXPECT_EQ(product, "a*(-b)");
  EXPECT_EQ(difference, "a - (-2)");
}

TEST_F(Print, IfThenElse) {
  Expr e = if_then_else(greater(x, 0.0), x, 0.0);
  EXPECT_EQ(to_modelica(e), "if x > 0 then x else 0");
  EXPECT_EQ(to_modelica(1.0 + e), "1 + (if x > 0 then x else 0)");
  // An if in the else branch needs no parentheses; in a condition it does.
  Expr chained = if_then_else(less(x, a), a, if_then_else(greater(x, b), b, x));
  EXPECT_EQ(to_modelica(chained), "if x < a then a else if x > b then b else x");
  Expr logical = if_then_else(
      Expr::create(Op::And, {less(a, b), Expr::create(Op::Not, {greater(x, c)})}), a, b);
  EXPECT_EQ(to_modelica(logical), "if a < b and not x > c then a else b");
}

TEST_F(Print, RelationsAndLogic) {
  EXPECT_EQ(to_modelica(less_equal(a + b, c * 2.0)), "a + b <= 2*c");
  EXPECT_EQ(to_modelica(Expr::create(Op::Or, {Expr::create(Op::And, {a, b}), c})), "a and b or c");
  EXPECT_EQ(to_modelica(Expr::create(Op::And, {a, Expr::create(Op::Or, {b, c})})),
            "a and (b or c)");
  EXPECT_EQ(to_modelica(Expr::create(Op::Ne, {a, b})), "a <> b");
}

TEST_F(Print, FunctionsAndTime) {
  EXPECT_EQ(to_modelica(sin(a + b)), "sin(a + b)");
  EXPECT_EQ(to_modelica(atan2(a, b)), "atan2(a, b)");
  EXPECT_EQ(to_modelica(max(a, 3.0 * b)), "max(a, 3*b)");
  EXPECT_EQ(to_modelica(der(x)), "der(x)");
  EXPECT_EQ(to_modelica(no_event(greater(x, 0.0))), "noEvent(x > 0)");
  EXPECT_EQ(to_modelica(10.0 * sin(Expr::time())), "10*sin(time)");
  EXPECT_EQ(to_modelica(Expr::create(Op::Initial, {})), "initial()");
}

TEST(FormatNumber, ShortestTextThatRoundTrips) {
  EXPECT_EQ(format_number(3.0), "3");
  EXPECT_EQ(format_number(0.1), "0.1");
  EXPECT_EQ(format_number(-2.5), "-2.5");
  for (double v : {0.1, 1.0 / 3.0, 2.0 / 3.0, 1e-300, 6.02214076e23, -2.5, 5e-324, DBL_MAX, DBL_MIN,
                   M_PI, 1e-5, 123456789.123456789, -0.0}) {
    std::string text = format_number(v);
    double back = std::strtod(text.c_str(), nullptr);
    EXPECT_EQ(back, v) << text;
    EXPECT_EQ(std::signbit(back), std::signbit(v)) << text;
  }
}

TEST(FormatNumber, NonFiniteValues) {
  EXPECT_EQ(format_number(std::nan("")), "NaN");
  EXPECT_EQ(format_number(std::numeric_limits<double>::infinity()), "Inf");
  EXPECT_EQ(format_number(-std::numeric_limits<double>::infinity()), "-Inf");
}

}  // namespace
}  // namespace causeway::symbolic
