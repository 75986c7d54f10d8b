// Tests of core/flatten/parameter_values.cpp: bindings evaluated in
// dependency order, cycles and non-parameters reported.
#include "core/flatten/parameter_values.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/common/error.hpp"

namespace causeway::flatten {
namespace {

using symbolic::Expr;

FlatParameter declare(const std::string& name) {
  FlatParameter p;
  p.symbol = symbolic::new_symbol(name);
  p.name = name;
  return p;
}
Expr ref(const FlatParameter& p) { return Expr::symbol(p.symbol); }

TEST(ParameterValues, EvaluatedInDependencyOrderWhateverTheDeclarationOrder) {
  FlatParameter R0 = declare("R0"), C0 = declare("C0"), tau = declare("tau"), f = declare("f");
  R0.binding = 1000.0;
  C0.binding = 1e-6;
  tau.binding = ref(R0) * ref(C0);
  f.binding = 1.0 / (2.0 * M_PI * ref(tau));
  std::vector<FlatParameter> parameters{f, tau, C0, R0};  // users before their inputs
  evaluate_parameters(parameters);
  EXPECT_DOUBLE_EQ(parameters[3].value, 1000.0);
  EXPECT_DOUBLE_EQ(parameters[2].value, 1e-6);
  EXPECT_DOUBLE_EQ(parameters[1].value, 1e-3);
  EXPECT_DOUBLE_EQ(parameters[0].value, 1.0 / (2.0 * M_PI * 1e-3));
}

TEST(ParameterValues, SharedInputIsEvaluatedOnce) {
  FlatParameter a = declare("a"), b = declare("b"), c = declare("c");
  a.binding = 3.0;
  b.binding = ref(a) + 1.0;
  c.binding = ref(a) * ref(b) + ref(a);
  std::vector<FlatParameter> parameters{c, b, a};
  evaluate_parameters(parameters);
  EXPECT_DOUBLE_EQ(parameters[0].value, 3.0 * 4.0 + 3.0);
}

TEST(ParameterValues, LongChainNeedsNoRecursion) {
  std::vector<FlatParameter> parameters;
  constexpr int kLength = 100000;
  for (int k = 0; k < kLength; ++k) parameters.push_back(declare("p" + std::to_string(k)));
  parameters[0].binding = 0.5;
  for (int k = 1; k < kLength; ++k) parameters[k].binding = ref(parameters[k - 1]) + 1.0;
  std::reverse(parameters.begin(), parameters.end());  // the deepest first
  evaluate_parameters(parameters);
  EXPECT_DOUBLE_EQ(parameters[0].value, 0.5 + (kLength - 1));
  EXPECT_DOUBLE_EQ(parameters.back().value, 0.5);
}

TEST(ParameterValues, CycleIsAModelErrorNamingItsMembers) {
  FlatParameter a = declare("a"), b = declare("b"), c = declare("c"), d = declare("d");
  d.binding = 1.0;
  a.binding = ref(b) + ref(d);
  b.binding = 2.0 * ref(c);
  c.binding = ref(a);
  std::vector<FlatParameter> parameters{d, a, b, c};
  try {
    evaluate_parameters(parameters);
    FAIL() << "expected a ModelError";
  } catch (const ModelError& e) {
    EXPECT_NE(e.message().find("circular: a -> b -> c -> a"), std::string::npos) << e.message();
    EXPECT_EQ(e.message().find("-> d"), std::string::npos)
        << "d is not in the cycle: " << e.message();
  }
}

TEST(ParameterValues, SelfReferenceIsACycle) {
  FlatParameter a = declare("a");
  a.binding = ref(a) + 1.0;
  std::vector<FlatParameter> parameters{a};
  EXPECT_THROW(evaluate_parameters(parameters), ModelError);
}

TEST(ParameterValues, BindingOverAVariableIsAModelError) {
  FlatParameter k = declare("k");
  symbolic::SymbolId v = symbolic::new_symbol("C.v");
  k.binding = 2.0 * Expr::symbol(v);
  k.where = {"m.yaml", 4, 7};
  std::vector<FlatParameter> parameters{k};
  try {
    evaluate_parameters(parameters);
    FAIL() << "expected a ModelError";
  } catch (const ModelError& e) {
    EXPECT_EQ(e.message(), "parameter 'k' depends on 'C.v', which is not a parameter");
    EXPECT_EQ(e.where().line, 4);
  }
}

}  // namespace
}  // namespace causeway::flatten
