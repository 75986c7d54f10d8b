#include "core/netlist/evaluate.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "core/common/error.hpp"
#include "core/netlist/expression_parser.hpp"

namespace causeway::netlist {
namespace {

const std::map<std::string, double> kParameters = {
    {"R0", 1000}, {"L", 1e-3}, {"C", 1e-6}, {"N", 10}};

double value_of(const std::string& text) {
  NumericResolver resolve = [](const ExprNode& name) {
    auto found = kParameters.find(to_string(name));
    if (found == kParameters.end())
      throw ModelError("no parameter '" + to_string(name) + "'", name.where);
    return found->second;
  };
  return evaluate(*parse_expression(text, {"p.yaml", 1, 1}), resolve);
}

TEST(Evaluate, ParameterExpressions) {
  EXPECT_DOUBLE_EQ(value_of("2*R0"), 2000);
  EXPECT_DOUBLE_EQ(value_of("sqrt(L*C)"), std::sqrt(1e-9));
  EXPECT_DOUBLE_EQ(value_of("N-1"), 9);
  EXPECT_DOUBLE_EQ(value_of("-2^2"), -4);
  EXPECT_DOUBLE_EQ(value_of("2^3^2"), 512);
  EXPECT_DOUBLE_EQ(value_of("1/(2*3)"), 1.0 / 6);
}

TEST(Evaluate, BuiltIns) {
  EXPECT_DOUBLE_EQ(value_of("atan2(1, 1)"), std::atan(1.0));
  EXPECT_DOUBLE_EQ(value_of("min(3, N) + max(3, N)"), 13);
  EXPECT_DOUBLE_EQ(value_of("mod(-7, 3)"), 2);   // x - floor(x/y)*y
  EXPECT_DOUBLE_EQ(value_of("rem(-7, 3)"), -1);  // x - trunc(x/y)*y
  EXPECT_DOUBLE_EQ(value_of("sign(-3) + abs(-2) + floor(2.7) + ceil(2.2)"), -1 + 2 + 2 + 3);
  EXPECT_DOUBLE_EQ(value_of("exp(log(5)) + log10(1000)"), 8);
  EXPECT_DOUBLE_EQ(value_of("noEvent(4) + smooth(1, 5) + homotopy(6, 0)"), 15);
  EXPECT_NEAR(value_of("sin(1)^2 + cos(1)^2 + tanh(0) + sinh(0) + cosh(0)"), 2, 1e-15);
}

TEST(Evaluate, RelationsLogicAndIf) {
  EXPECT_EQ(value_of("if N > 5 then 1 elseif N > 2 then 2 else 3"), 1);
  EXPECT_EQ(value_of("if N > 50 then 1 elseif N > 2 then 2 else 3"), 2);
  EXPECT_EQ(value_of("if N > 50 then 1 elseif N > 20 then 2 else 3"), 3);
  EXPECT_EQ(value_of("N >= 10 and not N <> 10"), 1);
  EXPECT_EQ(value_of("N < 10 or false"), 0);
  EXPECT_EQ(value_of("N == 10"), 1);
}

TEST(Evaluate, ErrorsNameTheProblem) {
  try {
    value_of("sqrtt(2)");
    FAIL();
  } catch (const ModelError& error) {
    EXPECT_NE(error.message().find("unknown function 'sqrtt'; did you mean 'sqrt'"),
              std::string::npos)
        << error.message();
  }
  EXPECT_THROW(value_of("der(R0)"), ModelError);
  EXPECT_THROW(value_of("atan2(1)"), ModelError);
  EXPECT_THROW(value_of("R1 + 1"), ModelError);
  EXPECT_EQ(evaluate_integer(*parse_expression("N/2", {}), [](const ExprNode&) { return 10.0; }),
            5);
  EXPECT_THROW(evaluate_integer(*parse_expression("N/3", {}), [](const ExprNode&) { return 10.0; }),
               ModelError);
}

}  // namespace
}  // namespace causeway::netlist
