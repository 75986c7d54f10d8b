#include "core/structure/matching.hpp"

#include <gtest/gtest.h>

namespace causeway::structure {
namespace {

BipartiteGraph make_graph(int num_variables, const std::vector<std::vector<int>>& equations) {
  BipartiteGraph graph;
  graph.num_variables = num_variables;
  for (const auto& incidence : equations) graph.add_equation(incidence);
  return graph;
}

void expect_consistent(const BipartiteGraph& graph, const Matching& matching) {
  ASSERT_EQ(static_cast<int>(matching.equation_to_variable.size()), graph.num_equations);
  ASSERT_EQ(static_cast<int>(matching.variable_to_equation.size()), graph.num_variables);
  for (int e = 0; e < graph.num_equations; ++e) {
    int v = matching.equation_to_variable[e];
    if (v == kNone) continue;
    EXPECT_EQ(matching.variable_to_equation[v], e);
    const auto& incidence = graph.equation_variables[e];
    EXPECT_TRUE(std::binary_search(incidence.begin(), incidence.end(), v));
  }
}

TEST(MaximumMatching, GreedyChoiceIsRepairedByAugmentingPath) {
  // Greedy matches e0 to v0, then e1 (only v0) needs the augmenting path e1-v0-e0-v1.
  BipartiteGraph graph = make_graph(2, {{0, 1}, {0}});
  Matching matching = maximum_matching(graph);
  expect_consistent(graph, matching);
  EXPECT_EQ(matching.size(), 2);
  EXPECT_EQ(matching.equation_to_variable, (std::vector<int>{1, 0}));
}

TEST(MaximumMatching, LongAugmentingPath) {
  // e_k uses v_k and v_{k+1}; the last equation only v_0: the greedy matching
  // e_k -> v_k must be shifted along the whole chain.
  const int n = 1000;
  std::vector<std::vector<int>> equations;
  for (int k = 0; k < n - 1; ++k) equations.push_back({k, k + 1});
  equations.push_back({0});
  BipartiteGraph graph = make_graph(n, equations);
  Matching matching = maximum_matching(graph);
  expect_consistent(graph, matching);
  EXPECT_EQ(matching.size(), n);
  EXPECT_EQ(matching.equation_to_variable[n - 1], 0);
  EXPECT_EQ(matching.equation_to_variable[0], 1);
}

TEST(MaximumMatching, UnmatchableVariablesAreKnown) {
  BipartiteGraph graph = make_graph(3, {{0, 1}, {1, 2}});
  std::vector<bool> matchable{false, true, true};
  Matching matching = maximum_matching(graph, &matchable);
  expect_consistent(graph, matching);
  EXPECT_EQ(matching.size(), 2);
  EXPECT_EQ(matching.equation_to_variable, (std::vector<int>{1, 2}));
  EXPECT_EQ(matching.variable_to_equation[0], kNone);
}

TEST(MaximumMatching, StructurallySingularSystemIsMaximumNotPerfect) {
  // Three equations share two variables: only two of them can be matched.
  BipartiteGraph graph = make_graph(3, {{0, 1}, {0, 1}, {0, 1}, {2}});
  Matching matching = maximum_matching(graph);
  expect_consistent(graph, matching);
  EXPECT_EQ(matching.size(), 3);
  EXPECT_EQ(matching.equation_to_variable[3], 2);
}

TEST(MaximumMatching, CompleteBipartiteGraphIsPerfect) {
  const int n = 50;
  std::vector<int> all;
  for (int v = 0; v < n; ++v) all.push_back(v);
  BipartiteGraph graph = make_graph(n, std::vector<std::vector<int>>(n, all));
  Matching matching = maximum_matching(graph);
  expect_consistent(graph, matching);
  EXPECT_EQ(matching.size(), n);
}

TEST(MaximumMatching, LargeTridiagonalSystemIsPerfect) {
  const int n = 200000;
  BipartiteGraph graph;
  graph.num_variables = n;
  for (int k = 0; k < n; ++k) {
    std::vector<int> incidence{k};
    if (k > 0) incidence.push_back(k - 1);
    if (k + 1 < n) incidence.push_back(k + 1);
    graph.add_equation(incidence);
  }
  Matching matching = maximum_matching(graph);
  EXPECT_EQ(matching.size(), n);
}

}  // namespace
}  // namespace causeway::structure
