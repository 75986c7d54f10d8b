#include "core/structure/diagnostics.hpp"

#include <gtest/gtest.h>

#include "core/structure/matching.hpp"

namespace causeway::structure {
namespace {

BipartiteGraph make_graph(int num_variables, const std::vector<std::vector<int>>& equations) {
  BipartiteGraph graph;
  graph.num_variables = num_variables;
  for (const auto& incidence : equations) graph.add_equation(incidence);
  return graph;
}

DulmageMendelsohn diagnose(const BipartiteGraph& graph,
                           const std::vector<bool>* matchable = nullptr) {
  return dulmage_mendelsohn(graph, maximum_matching(graph, matchable), matchable);
}

TEST(DulmageMendelsohn, RegularSystemIsNotSingular) {
  DulmageMendelsohn result = diagnose(make_graph(2, {{0, 1}, {1}}));
  EXPECT_FALSE(result.singular());
}

TEST(DulmageMendelsohn, TwoEquationsForOneVariableAreOverdetermined) {
  // e0: x = 1, e1: x + y = 2, e2: x = 3  — e0 and e2 both determine x.
  DulmageMendelsohn result = diagnose(make_graph(2, {{0}, {0, 1}, {0}}));
  EXPECT_TRUE(result.singular());
  EXPECT_EQ(result.overdetermined_equations, (std::vector<int>{0, 2}));
  EXPECT_EQ(result.overdetermined_variables, (std::vector<int>{0}));
  EXPECT_TRUE(result.underdetermined_equations.empty());
  EXPECT_TRUE(result.underdetermined_variables.empty());
}

TEST(DulmageMendelsohn, VariableThatAppearsNowhereIsUnderdetermined) {
  DulmageMendelsohn result = diagnose(make_graph(3, {{0}, {0, 1}}));
  EXPECT_TRUE(result.singular());
  EXPECT_TRUE(result.overdetermined_equations.empty());
  EXPECT_EQ(result.underdetermined_variables, (std::vector<int>{2}));
  EXPECT_TRUE(result.underdetermined_equations.empty());
}

TEST(DulmageMendelsohn, UnderdeterminedPairSharesOneEquation) {
  // e0: x + y = 1 with nothing else constraining x or y.
  DulmageMendelsohn result = diagnose(make_graph(3, {{0, 1}, {2}}));
  EXPECT_EQ(result.underdetermined_variables, (std::vector<int>{0, 1}));
  EXPECT_EQ(result.underdetermined_equations, (std::vector<int>{0}));
  EXPECT_TRUE(result.overdetermined_equations.empty());
}

TEST(DulmageMendelsohn, MixedOverAndUnderdeterminedParts) {
  // Over: e0, e1 both only on v0. Regular: e2 on v1. Under: e3 on v2, v3.
  BipartiteGraph graph = make_graph(4, {{0}, {0}, {1, 0}, {2, 3}});
  DulmageMendelsohn result = diagnose(graph);
  EXPECT_EQ(result.overdetermined_equations, (std::vector<int>{0, 1}));
  EXPECT_EQ(result.overdetermined_variables, (std::vector<int>{0}));
  EXPECT_EQ(result.underdetermined_equations, (std::vector<int>{3}));
  EXPECT_EQ(result.underdetermined_variables, (std::vector<int>{2, 3}));
}

TEST(DulmageMendelsohn, KnownVariablesAreIgnored) {
  // v1 is known: e0 determines v0, and e1 (only on v1) has nothing left to solve.
  BipartiteGraph graph = make_graph(2, {{0, 1}, {1}});
  std::vector<bool> matchable{true, false};
  DulmageMendelsohn result = diagnose(graph, &matchable);
  EXPECT_EQ(result.overdetermined_equations, (std::vector<int>{1}));
  EXPECT_TRUE(result.overdetermined_variables.empty());
  EXPECT_TRUE(result.underdetermined_variables.empty());
}

}  // namespace
}  // namespace causeway::structure
