// Tests of core/symbolic/traversal.cpp: post order without recursion.
#include "core/symbolic/traversal.hpp"

#include <gtest/gtest.h>

#include <unordered_map>

#include "core/symbolic/analysis.hpp"

namespace causeway::symbolic {
namespace {

TEST(PostOrder, ChildrenComeBeforeParentsAndSharedNodesOnce) {
  Expr x = Expr::symbol(new_symbol("x"));
  Expr s = sin(x);
  Expr e = s * s + s;  // s shared three times
  std::vector<Expr> order = post_order(e);
  std::unordered_map<const Node*, std::size_t> position;
  for (std::size_t k = 0; k < order.size(); ++k) {
    EXPECT_TRUE(position.emplace(order[k].node(), k).second) << "node visited twice";
  }
  // x, sin(x), sin(x)*sin(x), the sum: four distinct nodes.
  EXPECT_EQ(order.size(), 4u);
  EXPECT_TRUE(order.back().same(e));
  for (const Expr& n : order)
    for (const Expr& a : n.args()) EXPECT_LT(position.at(a.node()), position.at(n.node()));
}

TEST(PostOrder, SeveralRootsShareOneVisit) {
  Expr x = Expr::symbol(new_symbol("x"));
  Expr a = cos(x), b = cos(x) + 1.0;
  std::vector<Expr> roots{a, b};
  std::vector<Expr> order = post_order(roots);
  EXPECT_EQ(order.size(), 4u);  // x, cos(x), 1, cos(x) + 1
}

TEST(PostOrder, AppendSkipsVisitedNodes) {
  Expr x = Expr::symbol(new_symbol("x"));
  Expr inner = exp(x);
  std::unordered_set<const Node*> visited;
  std::vector<Expr> order;
  append_post_order(inner, visited, order);
  ASSERT_EQ(order.size(), 2u);
  append_post_order(inner * 3.0, visited, order);
  ASSERT_EQ(order.size(), 4u);  // only 3 and the product are new
  EXPECT_TRUE(order[2].is_constant(3.0));
  EXPECT_TRUE(order[3].same(3.0 * inner));
}

TEST(PostOrder, HundredThousandDeepChainDoesNotOverflowTheStack) {
  constexpr int kDepth = 100000;
  std::vector<Expr> xs;
  Expr chain = Expr::symbol(new_symbol("x0"));
  for (int k = 1; k <= kDepth; ++k) chain = sin(chain) + Expr::symbol(new_symbol("x"));
  std::vector<Expr> order = post_order(chain);
  // Per level: one symbol, the sin, the sum; plus the first symbol.
  EXPECT_EQ(order.size(), static_cast<std::size_t>(3 * kDepth + 1));
  EXPECT_TRUE(order.back().same(chain));
  // The passes built on post_order are just as deep-safe.
  EXPECT_EQ(symbols_of(chain).size(), static_cast<std::size_t>(kDepth + 1));
  EXPECT_TRUE(contains_op(chain, Op::Sin));
}

TEST(Linearize, ArgumentsArePositionsOfEarlierNodes) {
  Expr x = Expr::symbol(new_symbol("x")), y = Expr::symbol(new_symbol("y"));
  Expr s = sin(x * y);
  std::vector<Expr> roots{s + x, s};
  Linearized dag = linearize(roots);
  ASSERT_EQ(dag.nodes.size(), dag.arguments.size());
  EXPECT_EQ(dag.nodes.size(), 5u);  // x, y, x*y, sin, sum
  for (std::size_t k = 0; k < dag.nodes.size(); ++k)
    for (std::size_t j = 0; j < dag.nodes[k].arity(); ++j) {
      ASSERT_LT(dag.arguments[k][j], k);
      EXPECT_TRUE(dag.nodes[dag.arguments[k][j]].same(dag.nodes[k].arg(j)));
    }
  ASSERT_EQ(dag.roots.size(), 2u);
  EXPECT_TRUE(dag.nodes[dag.roots[0]].same(s + x));
  EXPECT_TRUE(dag.nodes[dag.roots[1]].same(s));
}

TEST(ForEachNode, VisitsEveryDistinctNodeOnceAndStopsEarly) {
  Expr x = Expr::symbol(new_symbol("x"));
  Expr c = cos(x);
  Expr e = c * c + c;
  std::unordered_map<const Node*, int> visits;
  for_each_node(e, [&](const Expr& n) {
    ++visits[n.node()];
    return true;
  });
  EXPECT_EQ(visits.size(), 4u);
  for (const auto& [node, count] : visits) EXPECT_EQ(count, 1);
  int seen = 0;
  for_each_node(e, [&](const Expr&) { return ++seen < 2; });
  EXPECT_EQ(seen, 2);
}

}  // namespace
}  // namespace causeway::symbolic
