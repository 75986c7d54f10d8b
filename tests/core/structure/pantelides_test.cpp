#include "core/structure/pantelides.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace causeway::structure {
namespace {

// Checks the documented invariants of a reduction: maps are mutually inverse,
// every differentiated equation has the structural incidence, and the matching
// pairs exactly the highest equations with the highest variables.
void expect_well_formed(const IndexReduction& r) {
  const BipartiteGraph& g = r.graph;
  ASSERT_EQ(static_cast<int>(r.variable_derivative.size()), g.num_variables);
  ASSERT_EQ(static_cast<int>(r.equation_derivative.size()), g.num_equations);
  for (int v = 0; v < g.num_variables; ++v) {
    if (r.variable_derivative[v] != kNone) {
      EXPECT_EQ(r.variable_integral[r.variable_derivative[v]], v);
      EXPECT_EQ(r.variable_order[r.variable_derivative[v]], r.variable_order[v] + 1);
    }
  }
  for (int e = 0; e < g.num_equations; ++e) {
    int d = r.equation_derivative[e];
    if (d != kNone) {
      EXPECT_EQ(r.equation_integral[d], e);
      EXPECT_EQ(r.equation_order[d], r.equation_order[e] + 1);
      std::vector<int> expected = g.equation_variables[e];
      for (int v : g.equation_variables[e]) expected.push_back(r.variable_derivative[v]);
      std::sort(expected.begin(), expected.end());
      expected.erase(std::unique(expected.begin(), expected.end()), expected.end());
      EXPECT_EQ(g.equation_variables[d], expected);
    }
    bool highest = d == kNone;
    EXPECT_EQ(r.matching.equation_to_variable[e] != kNone, highest) << "equation " << e;
  }
  for (int v = 0; v < g.num_variables; ++v) {
    bool highest = r.variable_derivative[v] == kNone;
    EXPECT_EQ(r.matching.variable_to_equation[v] != kNone, highest) << "variable " << v;
  }
  EXPECT_EQ(g.num_equations - r.num_input_equations, r.differentiated_equations);
}

BipartiteGraph make_graph(int num_variables, const std::vector<std::vector<int>>& equations) {
  BipartiteGraph graph;
  graph.num_variables = num_variables;
  for (const auto& incidence : equations) graph.add_equation(incidence);
  return graph;
}

// Cartesian pendulum. Variables: x y vx vy F der_x der_y der_vx der_vy.
enum PendulumVariable { x, y, vx, vy, F, der_x, der_y, der_vx, der_vy };
BipartiteGraph pendulum() {
  return make_graph(9, {
                           {der_x, vx},     // der_x = vx
                           {der_y, vy},     // der_y = vy
                           {der_vx, x, F},  // m der_vx = -x F
                           {der_vy, y, F},  // m der_vy = -y F - m g
                           {x, y},          // x^2 + y^2 = L^2
                       });
}
std::vector<int> pendulum_derivatives() {
  return {der_x, der_y, der_vx, der_vy, kNone, kNone, kNone, kNone, kNone};
}

TEST(Pantelides, PendulumIsIndexThree) {
  IndexReduction r = pantelides(pendulum(), pendulum_derivatives());
  expect_well_formed(r);
  EXPECT_EQ(r.index, 3);
  EXPECT_EQ(r.differentiated_equations, 4);
  // The constraint twice, the two velocity equations once, Newton's laws never.
  int constraint_once = r.equation_derivative[4];
  ASSERT_NE(constraint_once, kNone);
  ASSERT_NE(r.equation_derivative[constraint_once], kNone);
  EXPECT_EQ(r.equation_derivative[r.equation_derivative[constraint_once]], kNone);
  EXPECT_NE(r.equation_derivative[0], kNone);
  EXPECT_NE(r.equation_derivative[1], kNone);
  EXPECT_EQ(r.equation_derivative[2], kNone);
  EXPECT_EQ(r.equation_derivative[3], kNone);
  // Second derivatives of x and y were created; nothing else.
  EXPECT_EQ(r.graph.num_variables, 11);
  int der2_x = r.variable_derivative[der_x];
  int der2_y = r.variable_derivative[der_y];
  ASSERT_NE(der2_x, kNone);
  ASSERT_NE(der2_y, kNone);
  EXPECT_EQ(r.variable_order[der2_x], 2);
  EXPECT_EQ(r.variable_derivative[F], kNone);
  // d/dt (x^2 + y^2) involves x, y, der_x, der_y.
  EXPECT_EQ(r.graph.equation_variables[constraint_once], (std::vector<int>{x, y, der_x, der_y}));
  EXPECT_EQ(r.equation_order[r.equation_derivative[constraint_once]], 2);
}

TEST(Pantelides, CapacitorAcrossVoltageSourceIsIndexTwo) {
  // C der(u) = i; u = V(t). Variables u, i, der_u.
  IndexReduction r = pantelides(make_graph(3, {{2, 1}, {0}}), {2, kNone, kNone});
  expect_well_formed(r);
  EXPECT_EQ(r.index, 2);
  EXPECT_EQ(r.differentiated_equations, 1);
  EXPECT_EQ(r.equation_derivative[0], kNone);
  int differentiated = r.equation_derivative[1];
  ASSERT_EQ(differentiated, 2);
  EXPECT_EQ(r.graph.equation_variables[differentiated], (std::vector<int>{0, 2}));
  EXPECT_EQ(r.matching.equation_to_variable[differentiated], 2);  // der(u) = dV/dt
  EXPECT_EQ(r.matching.equation_to_variable[0], 1);               // i = C der(u)
  EXPECT_EQ(r.graph.num_variables, 3);
}

TEST(Pantelides, PrescribedMotionOfSecondOrderSystemIsIndexThree) {
  // der2_x = F; x = sin(t). Variables x, der_x, der2_x (chain given), F.
  IndexReduction r = pantelides(make_graph(4, {{2, 3}, {0}}), {1, 2, kNone, kNone});
  expect_well_formed(r);
  EXPECT_EQ(r.index, 3);
  EXPECT_EQ(r.differentiated_equations, 2);
  int twice = r.equation_derivative[r.equation_derivative[1]];
  ASSERT_NE(twice, kNone);
  EXPECT_EQ(r.graph.equation_variables[twice], (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(r.matching.equation_to_variable[twice], 2);
  EXPECT_EQ(r.matching.equation_to_variable[0], 3);
  EXPECT_EQ(r.graph.num_variables, 4);
}

TEST(Pantelides, IndexOneSystemIsUntouched) {
  // RC: C der(u) = i; u + R i = V. Variables u, i, der_u.
  BipartiteGraph graph = make_graph(3, {{2, 1}, {0, 1}});
  IndexReduction r = pantelides(graph, {2, kNone, kNone});
  expect_well_formed(r);
  EXPECT_EQ(r.index, 1);
  EXPECT_EQ(r.differentiated_equations, 0);
  EXPECT_EQ(r.graph.equation_variables, graph.equation_variables);
  EXPECT_EQ(r.matching.equation_to_variable, (std::vector<int>{2, 1}));
}

TEST(Pantelides, OdeIsIndexZero) {
  // der(x) = -y; der(y) = x.
  IndexReduction r = pantelides(make_graph(4, {{2, 1}, {3, 0}}), {2, 3, kNone, kNone});
  expect_well_formed(r);
  EXPECT_EQ(r.index, 0);
  EXPECT_EQ(r.differentiated_equations, 0);
}

TEST(Pantelides, AlgebraicSystemWithoutDerivativeMapIsIndexOne) {
  IndexReduction r = pantelides(make_graph(2, {{0, 1}, {1}}), {});
  expect_well_formed(r);
  EXPECT_EQ(r.index, 1);
  EXPECT_EQ(r.variable_derivative, (std::vector<int>{kNone, kNone}));
}

TEST(Pantelides, UnderAndOverdeterminedSystemThrowsWithDiagnosis) {
  // e0: x = 1, e1: x = 2; y occurs nowhere.
  try {
    pantelides(make_graph(2, {{0}, {0}}), {});
    FAIL() << "expected StructuralError";
  } catch (const StructuralError& error) {
    EXPECT_EQ(error.diagnosis().overdetermined_equations, (std::vector<int>{0, 1}));
    EXPECT_EQ(error.diagnosis().overdetermined_variables, (std::vector<int>{0}));
    EXPECT_EQ(error.diagnosis().underdetermined_variables, (std::vector<int>{1}));
    EXPECT_NE(std::string(error.what()).find("over-determined: equations {0, 1}"),
              std::string::npos);
    EXPECT_NE(std::string(error.what()).find("under-determined: variables {1}"), std::string::npos);
  }
}

TEST(Pantelides, DerivativeAndVariableAreOneUnknown) {
  // der(x) = 1 and x = 0: two equations for the one unknown family {x, der_x};
  // no differentiation can fix this. The family is named by x.
  try {
    pantelides(make_graph(2, {{1}, {0}}), {1, kNone});
    FAIL() << "expected StructuralError";
  } catch (const StructuralError& error) {
    EXPECT_EQ(error.diagnosis().overdetermined_equations, (std::vector<int>{0, 1}));
    EXPECT_EQ(error.diagnosis().overdetermined_variables, (std::vector<int>{0}));
    EXPECT_TRUE(error.diagnosis().underdetermined_variables.empty());
  }
}

TEST(Pantelides, StructuralErrorIsAModelError) {
  EXPECT_THROW(pantelides(make_graph(1, {{}}), {}), ModelError);
}

TEST(Pantelides, ManyParallelCapacitorsAreIndexTwo) {
  // n capacitors C der(u_k) = i_k, u_k = u_{k+1}, sum i_k = I(t).
  // Variables: u_k = k, i_k = n + k, der_u_k = 2n + k.
  const int n = 2000;
  BipartiteGraph graph;
  graph.num_variables = 3 * n;
  std::vector<int> derivative(3 * n, kNone);
  std::vector<int> currents;
  for (int k = 0; k < n; ++k) {
    derivative[k] = 2 * n + k;
    graph.add_equation({2 * n + k, n + k});
    if (k + 1 < n) graph.add_equation({k, k + 1});
    currents.push_back(n + k);
  }
  graph.add_equation(currents);
  IndexReduction r = pantelides(graph, derivative);
  expect_well_formed(r);
  EXPECT_EQ(r.index, 2);
  EXPECT_EQ(r.differentiated_equations, n - 1);
  EXPECT_EQ(r.graph.num_variables, 3 * n);
}

TEST(Pantelides, LongIndexOneLadderNeedsNoDifferentiation) {
  // RC ladder: C der(v_k) = i_k - i_{k+1}; R i_k = v_{k-1} - v_k.
  // Variables: v_k = k, i_k = n + k, der_v_k = 2n + k.
  const int n = 100000;
  BipartiteGraph graph;
  graph.num_variables = 3 * n;
  std::vector<int> derivative(3 * n, kNone);
  for (int k = 0; k < n; ++k) {
    derivative[k] = 2 * n + k;
    graph.add_equation(k + 1 < n ? std::vector<int>{2 * n + k, n + k, n + k + 1}
                                 : std::vector<int>{2 * n + k, n + k});
    graph.add_equation(k > 0 ? std::vector<int>{n + k, k - 1, k} : std::vector<int>{n + k, k});
  }
  IndexReduction r = pantelides(graph, derivative);
  EXPECT_EQ(r.differentiated_equations, 0);
  EXPECT_EQ(r.index, 1);
  EXPECT_EQ(r.matching.size(), 2 * n);
}

}  // namespace
}  // namespace causeway::structure
