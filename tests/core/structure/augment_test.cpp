// Tests of core/structure/augment.cpp: growing an existing matching by
// augmenting paths from chosen equations only.
#include "core/structure/augment.hpp"

#include <gtest/gtest.h>

#include "core/structure/matching.hpp"

namespace causeway::structure {
namespace {

BipartiteGraph graph_of(int variables, const std::vector<std::vector<int>>& equations) {
  BipartiteGraph graph;
  graph.num_variables = variables;
  for (const auto& e : equations) graph.add_equation(e);
  return graph;
}

Matching matching_of(const BipartiteGraph& graph, const std::vector<std::pair<int, int>>& pairs) {
  Matching m;
  m.equation_to_variable.assign(graph.num_equations, kNone);
  m.variable_to_equation.assign(graph.num_variables, kNone);
  for (auto [e, v] : pairs) {
    m.equation_to_variable[e] = v;
    m.variable_to_equation[v] = e;
  }
  return m;
}

void expect_consistent(const Matching& m) {
  for (std::size_t e = 0; e < m.equation_to_variable.size(); ++e) {
    if (m.equation_to_variable[e] == kNone) continue;
    EXPECT_EQ(m.variable_to_equation[m.equation_to_variable[e]], static_cast<int>(e));
  }
  for (std::size_t v = 0; v < m.variable_to_equation.size(); ++v) {
    if (m.variable_to_equation[v] == kNone) continue;
    EXPECT_EQ(m.equation_to_variable[m.variable_to_equation[v]], static_cast<int>(v));
  }
}

TEST(AugmentMatching, FreeVariableIsTakenDirectly) {
  BipartiteGraph g = graph_of(2, {{0}, {0, 1}});
  Matching m = matching_of(g, {{0, 0}});
  EXPECT_TRUE(augment_matching(g, m, {1}).empty());
  EXPECT_EQ(m.equation_to_variable[1], 1);
  EXPECT_EQ(m.equation_to_variable[0], 0);
}

TEST(AugmentMatching, PathThroughMatchedEquationsKeepsMatchedVariablesMatched) {
  // e0-v0 and e1-v1 matched; e2 sees only v0. Path e2→v0→e0→v1→e1→v2.
  BipartiteGraph g = graph_of(3, {{0, 1}, {1, 2}, {0}});
  Matching m = matching_of(g, {{0, 0}, {1, 1}});
  EXPECT_TRUE(augment_matching(g, m, {2}).empty());
  expect_consistent(m);
  EXPECT_EQ(m.size(), 3);
  EXPECT_EQ(m.equation_to_variable[2], 0);
  EXPECT_EQ(m.equation_to_variable[0], 1);
  EXPECT_EQ(m.equation_to_variable[1], 2);
  for (int v : {0, 1})
    EXPECT_NE(m.variable_to_equation[v], kNone) << "v" << v << " was matched before";
}

TEST(AugmentMatching, UnmatchableEquationIsReturnedAndTheMatchingUnchanged) {
  // e2 and e0 compete for v0 alone; e1 owns v1.
  BipartiteGraph g = graph_of(2, {{0}, {1}, {0}});
  Matching m = matching_of(g, {{0, 0}, {1, 1}});
  Matching before = m;
  EXPECT_EQ(augment_matching(g, m, {2}), (std::vector<int>{2}));
  EXPECT_EQ(m.equation_to_variable, before.equation_to_variable);
  EXPECT_EQ(m.variable_to_equation, before.variable_to_equation);
}

TEST(AugmentMatching, SeveralEquationsOnlyTheFailingOnesReturned) {
  // Two initial conditions for one state x (v0), one for y (v1).
  BipartiteGraph g = graph_of(2, {{0}, {0}, {1}});
  Matching m = matching_of(g, {});
  EXPECT_EQ(augment_matching(g, m, {0, 1, 2}), (std::vector<int>{1}));
  expect_consistent(m);
  EXPECT_EQ(m.size(), 2);
}

TEST(AugmentMatching, AlreadyMatchedEquationsAreSkipped) {
  BipartiteGraph g = graph_of(1, {{0}});
  Matching m = matching_of(g, {{0, 0}});
  EXPECT_TRUE(augment_matching(g, m, {0}).empty());
  EXPECT_EQ(m.equation_to_variable[0], 0);
}

TEST(AugmentMatching, UnmatchableVariablesAreNotUsed) {
  BipartiteGraph g = graph_of(2, {{0, 1}});
  Matching m = matching_of(g, {});
  std::vector<bool> matchable{false, true};
  EXPECT_TRUE(augment_matching(g, m, {0}, &matchable).empty());
  EXPECT_EQ(m.equation_to_variable[0], 1);
  Matching none = matching_of(g, {});
  std::vector<bool> nothing{false, false};
  EXPECT_EQ(augment_matching(g, none, {0}, &nothing), (std::vector<int>{0}));
}

TEST(AugmentMatching, CompletesAMaximumMatchingOfTheDae) {
  // The DAE's matching covers v1, v2; initial conditions take the state v0.
  BipartiteGraph g = graph_of(3, {{0, 1}, {1, 2}});
  std::vector<bool> not_state{false, true, true};
  Matching m = maximum_matching(g, &not_state);
  ASSERT_EQ(m.size(), 2);
  int condition = g.add_equation({0, 1});
  m.equation_to_variable.resize(g.num_equations, kNone);
  EXPECT_TRUE(augment_matching(g, m, {condition}).empty());
  EXPECT_EQ(m.equation_to_variable[condition], 0);
  EXPECT_EQ(m.size(), 3);
}

TEST(AugmentMatching, LongAlternatingChainNeedsNoRecursion) {
  // e_k sees v_k and v_{k+1}, matched e_k–v_k; the new equation sees v_0 only:
  // the augmenting path runs the whole chain of 1e5 equations.
  constexpr int kLength = 100000;
  BipartiteGraph g;
  g.num_variables = kLength + 1;
  std::vector<std::pair<int, int>> pairs;
  for (int k = 0; k < kLength; ++k) {
    g.add_equation({k, k + 1});
    pairs.emplace_back(k, k);
  }
  int last = g.add_equation({0});
  Matching m = matching_of(g, pairs);
  EXPECT_TRUE(augment_matching(g, m, {last}).empty());
  EXPECT_EQ(m.size(), kLength + 1);
  EXPECT_EQ(m.equation_to_variable[kLength - 1], kLength);
}

}  // namespace
}  // namespace causeway::structure
