#include "core/structure/blt.hpp"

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

// Each block's equations only use variables of the same or earlier blocks or knowns,
// and every matched equation appears in exactly one block with its matched variable.
void expect_solvable_order(const BipartiteGraph& graph, const Matching& matching,
                           const std::vector<bool>& unknown, const std::vector<Block>& blocks) {
  std::vector<int> block_of(graph.num_variables, -1);
  std::vector<int> seen_equation(graph.num_equations, 0);
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    ASSERT_EQ(blocks[b].equations.size(), blocks[b].variables.size());
    for (std::size_t k = 0; k < blocks[b].equations.size(); ++k) {
      EXPECT_EQ(matching.equation_to_variable[blocks[b].equations[k]], blocks[b].variables[k]);
      block_of[blocks[b].variables[k]] = static_cast<int>(b);
      ++seen_equation[blocks[b].equations[k]];
    }
    for (int e : blocks[b].equations) {
      for (int v : graph.equation_variables[e]) {
        if (!unknown[v]) continue;
        EXPECT_NE(block_of[v], -1) << "equation " << e << " uses later variable " << v;
      }
    }
  }
  for (int e = 0; e < graph.num_equations; ++e) {
    EXPECT_EQ(seen_equation[e], matching.equation_to_variable[e] == kNone ? 0 : 1);
  }
}

TEST(BltSort, TriangularSystemGivesScalarBlocksInOrder) {
  // e0: v2 = 1; e1: v0 = v2; e2: v1 = v0 + v2 (declared out of order on purpose).
  BipartiteGraph graph = make_graph(3, {{2}, {0, 2}, {0, 1, 2}});
  Matching matching = maximum_matching(graph);
  std::vector<bool> unknown(3, true);
  std::vector<Block> blocks = blt_sort(graph, matching, unknown);
  ASSERT_EQ(blocks.size(), 3u);
  EXPECT_EQ(blocks[0].equations, (std::vector<int>{0}));
  EXPECT_EQ(blocks[0].variables, (std::vector<int>{2}));
  EXPECT_EQ(blocks[1].variables, (std::vector<int>{0}));
  EXPECT_EQ(blocks[2].variables, (std::vector<int>{1}));
  expect_solvable_order(graph, matching, unknown, blocks);
}

TEST(BltSort, AlgebraicLoopIsOneBlock) {
  // e0: v0 = 1; e1: v1 + v2 = v0; e2: v1 - v2 = 0; e3: v3 = v1.
  BipartiteGraph graph = make_graph(4, {{0}, {0, 1, 2}, {1, 2}, {1, 3}});
  Matching matching = maximum_matching(graph);
  ASSERT_EQ(matching.size(), 4);
  std::vector<bool> unknown(4, true);
  std::vector<Block> blocks = blt_sort(graph, matching, unknown);
  ASSERT_EQ(blocks.size(), 3u);
  EXPECT_EQ(blocks[0].equations, (std::vector<int>{0}));
  EXPECT_EQ(blocks[1].equations, (std::vector<int>{1, 2}));
  EXPECT_EQ(blocks[2].equations, (std::vector<int>{3}));
  expect_solvable_order(graph, matching, unknown, blocks);
}

TEST(BltSort, KnownVariablesCreateNoDependency) {
  // v0 is known (a state): e0 and e1 are independent of each other.
  BipartiteGraph graph = make_graph(3, {{0, 1}, {0, 1, 2}});
  std::vector<bool> unknown{false, true, true};
  Matching matching = maximum_matching(graph, &unknown);
  std::vector<Block> blocks = blt_sort(graph, matching, unknown);
  ASSERT_EQ(blocks.size(), 2u);
  expect_solvable_order(graph, matching, unknown, blocks);
}

TEST(BltSort, UnmatchedEquationsAreLeftOut) {
  BipartiteGraph graph = make_graph(1, {{0}, {0}});
  Matching matching{{0, kNone}, {0}};
  std::vector<Block> blocks = blt_sort(graph, matching, {true});
  ASSERT_EQ(blocks.size(), 1u);
  EXPECT_EQ(blocks[0].equations, (std::vector<int>{0}));
}

TEST(BltSort, RandomizedPropertyHolds) {
  // A pseudo-random sparse system with a known perfect matching e_k -> v_k.
  const int n = 300;
  BipartiteGraph graph;
  graph.num_variables = n;
  unsigned state = 12345;
  auto next = [&state] { return (state = state * 1103515245u + 12345u) >> 8; };
  Matching matching;
  for (int k = 0; k < n; ++k) {
    std::vector<int> incidence{k};
    for (int extra = 0; extra < 2; ++extra) incidence.push_back(static_cast<int>(next() % n));
    graph.add_equation(incidence);
    matching.equation_to_variable.push_back(k);
    matching.variable_to_equation.push_back(k);
  }
  std::vector<bool> unknown(n, true);
  std::vector<Block> blocks = blt_sort(graph, matching, unknown);
  expect_solvable_order(graph, matching, unknown, blocks);
}

TEST(BltSort, LongChainDoesNotOverflowTheStack) {
  // e_k: v_k = f(v_{k+1}), e_{n-1}: v_{n-1} = 1 — the depth-first search from e_0
  // descends n levels; the whole chain is n scalar blocks, last equation first.
  const int n = 100000;
  BipartiteGraph graph;
  graph.num_variables = n;
  for (int k = 0; k < n; ++k) {
    graph.add_equation(k + 1 < n ? std::vector<int>{k, k + 1} : std::vector<int>{k});
  }
  Matching matching = maximum_matching(graph);
  std::vector<bool> unknown(n, true);
  std::vector<Block> blocks = blt_sort(graph, matching, unknown);
  ASSERT_EQ(static_cast<int>(blocks.size()), n);
  EXPECT_EQ(blocks.front().equations, (std::vector<int>{n - 1}));
  EXPECT_EQ(blocks.back().equations, (std::vector<int>{0}));
  expect_solvable_order(graph, matching, unknown, blocks);
}

TEST(BltSort, LongCycleIsOneBlock) {
  // e_k uses v_k and v_{k+1 mod n}: one algebraic loop of size n.
  const int n = 100000;
  BipartiteGraph graph;
  graph.num_variables = n;
  for (int k = 0; k < n; ++k) graph.add_equation({k, (k + 1) % n});
  Matching matching = maximum_matching(graph);
  std::vector<Block> blocks = blt_sort(graph, matching, std::vector<bool>(n, true));
  ASSERT_EQ(blocks.size(), 1u);
  EXPECT_EQ(static_cast<int>(blocks[0].equations.size()), n);
}

}  // namespace
}  // namespace causeway::structure
