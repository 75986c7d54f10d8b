#include "core/netlist/flow_scalars.hpp"

#include <gtest/gtest.h>

#include "core/netlist/netlist_reader.hpp"

namespace causeway::netlist {
namespace {

TEST(FlowScalars, ProtectsOnlyModelicaBracketsAndCommas) {
  const std::string text =
      "a: [V.p, cell[1].p]\n"
      "b: [[0, 0], [10, 2.5]]\n"
      "c: [reinit(v, -0.8*pre(v))]  # a, [comment]\n"
      "d: x[1] + f(a, b)\n"
      "e: {for: \"i in f(1, [2])\", connect: [T[1,2].p, q]}\n";
  std::string protected_text = yaml::protect_flow_text(text);
  ASSERT_EQ(protected_text.size(), text.size());
  EXPECT_EQ(yaml::restore_flow_text(protected_text), text);
  auto lines = [](const std::string& all) {
    std::vector<std::string> out;
    for (std::size_t start = 0, end; start < all.size(); start = end + 1) {
      end = all.find('\n', start);
      out.push_back(all.substr(start, end - start));
    }
    return out;
  };
  auto before = lines(text), after = lines(protected_text);
  EXPECT_NE(after[0], before[0]);  // cell[1] is protected
  EXPECT_EQ(after[1], before[1]);  // a matrix stays a flow list of lists
  EXPECT_NE(after[2], before[2]);  // reinit(v, ...) is protected ...
  EXPECT_EQ(after[3], before[3]);  // block context needs no protection
  EXPECT_EQ(protected_text.substr(protected_text.find("# a"), 14), "# a, [comment]");
  EXPECT_NE(protected_text.find("\"i in f(1, [2])\""), std::string::npos);  // quoted text untouched
}

TEST(FlowScalars, NetlistEventExampleReads) {
  // NETLIST.md 1.3, verbatim.
  ModelDecl model = read_netlist_string(R"(equations:
  - when: sample(0, 1e-3)
    do: [u = pre(u) + k*e]
  - when: h < 0
    do: [reinit(v, -0.8*pre(v))]
)",
                                        "events.yaml");
  ASSERT_EQ(model.equations.size(), 2u);
  const WhenDecl& sampled = *model.equations[0].when;
  EXPECT_EQ(to_string(*sampled.condition), "sample(0, 0.001)");
  EXPECT_EQ(to_string(*sampled.body[0].equation->rhs), "pre(u) + k*e");
  const WhenDecl& bounce = *model.equations[1].when;
  ASSERT_EQ(bounce.body.size(), 1u);
  ASSERT_TRUE(bounce.body[0].reinit);
  EXPECT_EQ(to_string(*bounce.body[0].reinit->value), "-0.8*pre(v)");
  EXPECT_EQ(bounce.body[0].where.str(), "events.yaml:5:10");
  EXPECT_EQ(bounce.body[0].reinit->value->where.str(), "events.yaml:5:20");
}

TEST(FlowScalars, UnquotedForHeaderAndApostrophes) {
  ModelDecl model = read_netlist_string(R"(description: it's a chain, [really]
components:
  cell: {type: Cell, count: 3}
connections:
  - {for: i in 1:2, connect: [cell[i].n, cell[i+1].p]}  # chain, [cells]
)",
                                        "chain.yaml");
  EXPECT_EQ(model.description, "it's a chain, [really]");
  ASSERT_EQ(model.connections.size(), 1u);
  EXPECT_EQ(to_string(*model.connections[0].loop[0].stop), "2");
  EXPECT_EQ(model.connections[0].connectors[1].text, "cell[i+1].p");
}

}  // namespace
}  // namespace causeway::netlist
