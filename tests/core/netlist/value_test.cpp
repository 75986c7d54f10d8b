#include "core/netlist/value.hpp"

#include <gtest/gtest.h>

#include "core/common/error.hpp"
#include "core/netlist/netlist_reader.hpp"

namespace causeway::netlist {
namespace {

double resolve(const ExprNode& name) {
  if (name.is_identifier("R0")) return 1000;
  throw ModelError("no parameter '" + to_string(name) + "'", name.where);
}

TEST(Value, ScalarsVectorsAndMatrices) {
  ModelDecl model = read_netlist_string(R"(parameters:
  a: 1 kOhm
  b: 2*R0
  c: [1, 2 ms, R0]
  table: [[0, 0], [10, 2.5], [20, 4]]
  ragged: [[0, 0], [1]]
  flag: true
  v: 3 A
equations: [x = 1]
)",
                                        "values.yaml");
  auto& p = model.parameters;
  EXPECT_DOUBLE_EQ(value_to_number(p[0].value, "Ohm", resolve), 1000);
  EXPECT_DOUBLE_EQ(value_to_number(p[1].value, "Ohm", resolve), 2000);
  EXPECT_EQ(value_to_vector(p[2].value, "s", resolve), (std::vector<double>{1, 2e-3, 1000}));
  auto table = value_to_matrix(p[3].value, "", resolve);
  ASSERT_EQ(table.size(), 3u);
  EXPECT_EQ(table[1], (std::vector<double>{10, 2.5}));
  EXPECT_THROW(value_to_matrix(p[4].value, "", resolve), ModelError);
  EXPECT_EQ(value_to_number(p[5].value, "", resolve), 1);
  try {
    value_to_number(p[6].value, "V", resolve);
    FAIL();
  } catch (const ModelError& error) {
    EXPECT_EQ(error.message(), "unit 'A' (A) does not fit parameter unit 'V' (m2.kg.s-3.A-1)");
    EXPECT_EQ(error.where().str(), "values.yaml:8:6");
  }
  EXPECT_EQ(value_expression(p[0].value, "Ohm")->number, 1000);
  EXPECT_EQ(value_expression(p[1].value, "Ohm")->kind, ExprNode::Kind::Binary);
}

}  // namespace
}  // namespace causeway::netlist
