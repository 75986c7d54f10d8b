#include "core/structure/bipartite_graph.hpp"

#include <gtest/gtest.h>

namespace causeway::structure {
namespace {

TEST(BipartiteGraph, AddEquationSortsAndDeduplicates) {
  BipartiteGraph graph;
  graph.num_variables = 3;
  EXPECT_EQ(graph.add_equation({2, 0, 2}), 0);
  EXPECT_EQ(graph.add_variable(), 3);
  EXPECT_EQ(graph.add_equation({3, 1}), 1);
  EXPECT_EQ(graph.equation_variables[0], (std::vector<int>{0, 2}));
  auto transpose = graph.variable_equations();
  EXPECT_EQ(transpose[0], (std::vector<int>{0}));
  EXPECT_TRUE(transpose[1] == std::vector<int>{1});
  EXPECT_EQ(transpose[2], (std::vector<int>{0}));
  EXPECT_EQ(transpose[3], (std::vector<int>{1}));
}

TEST(BipartiteGraph, AddEquationRejectsUnknownVariable) {
  BipartiteGraph graph;
  graph.num_variables = 1;
  EXPECT_THROW(graph.add_equation({1}), std::logic_error);
}

TEST(BipartiteGraph, IncidenceStringMarksMatching) {
  BipartiteGraph graph;
  graph.num_variables = 3;
  graph.add_equation({0, 1});
  graph.add_equation({1, 2});
  Matching matching{{1, 2}, {kNone, 0, 1}};
  EXPECT_EQ(matching.size(), 2);
  EXPECT_EQ(incidence_string(graph, &matching),
            "  012\n"
            "0 xM.\n"
            "1 .xM\n");
  EXPECT_EQ(incidence_string(graph), "  012\n0 xx.\n1 .xx\n");
}

TEST(BipartiteGraph, IncidenceStringLabelsTwoDigitColumns) {
  BipartiteGraph graph;
  graph.num_variables = 11;
  graph.add_equation({10});
  std::string text = incidence_string(graph);
  EXPECT_EQ(text,
            "  00000000001\n"
            "  01234567890\n"
            "0 ..........x\n");
}

TEST(IndexList, JoinsWithCommas) {
  EXPECT_EQ(index_list({}), "");
  EXPECT_EQ(index_list({3, 5, 8}), "3, 5, 8");
}

}  // namespace
}  // namespace causeway::structure
