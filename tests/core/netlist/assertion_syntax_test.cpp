// Tests of core/netlist/assertion_syntax.cpp: assert(condition, "message"
// [, level]) as a when block on the violation, and clear errors at the
// column of what is wrong.
#include "core/netlist/assertion_syntax.hpp"

#include <gtest/gtest.h>

#include "core/common/error.hpp"

namespace causeway::netlist {
namespace {

const SourceLocation kAt{"m.yaml", 7, 10};

TEST(AssertionSyntax, RecognizesOnlyCallsOfAssert) {
  EXPECT_TRUE(is_assertion("assert(x > 0, \"m\")"));
  EXPECT_TRUE(is_assertion("  assert (x > 0, \"m\")"));
  EXPECT_FALSE(is_assertion("asserted = x"));
  EXPECT_FALSE(is_assertion("assert_ok = x > 0"));
  EXPECT_FALSE(is_assertion("y = assert"));
}

TEST(AssertionSyntax, ConditionIsNegatedAndMessageAndLevelAreKept) {
  WhenDecl error = parse_assertion("assert(T > 0 and T < 1000, \"T out of range, \\\"K\\\"\")", kAt);
  EXPECT_EQ(to_string(*error.condition), "not (T > 0 and T < 1000)");
  EXPECT_EQ(error.condition_text, "T > 0 and T < 1000");
  ASSERT_TRUE(error.assertion_message);
  EXPECT_EQ(*error.assertion_message, "T out of range, \"K\"");
  EXPECT_FALSE(error.assertion_warning);
  EXPECT_TRUE(error.body.empty());

  WhenDecl warning = parse_assertion("assert(v < 2, \"above 2 V\", AssertionLevel.warning)", kAt);
  EXPECT_TRUE(warning.assertion_warning);
  EXPECT_EQ(*warning.assertion_message, "above 2 V");
  EXPECT_FALSE(parse_assertion("assert(v < 2, \"m\", AssertionLevel.error)", kAt).assertion_warning);
  // The condition's nodes point into the netlist: after "assert(".
  EXPECT_EQ(warning.condition->where.column, kAt.column + 7);
}

void expect_error(const std::string& text, const std::string& part, int column) {
  try {
    parse_assertion(text, kAt);
    FAIL() << "expected a ModelError for " << text;
  } catch (const ModelError& e) {
    EXPECT_NE(e.message().find(part), std::string::npos) << e.message();
    EXPECT_NE(e.message().find("assert(condition, \"message\")"), std::string::npos) << e.message();
    EXPECT_EQ(e.where().line, 7);
    EXPECT_EQ(e.where().column, kAt.column + column) << e.message();
  }
}

TEST(AssertionSyntax, MalformedCallsAreErrorsAtTheirColumn) {
  expect_error("assert(x > 0, \"m\"", "no closing parenthesis", 17);  // the end
  expect_error("assert(x > 0)", "no message in quotes", 7);
  expect_error("assert(\"m\")", "a condition, then a comma", 7);
  expect_error("assert(x > 0, \"m)", "closing quote is missing", 14);
  expect_error("assert(x > 0, \"m\" x)", "'x' after the message", 17);
  expect_error("assert(x > 0, \"m\", AssertionLevel.fatal)", "AssertionLevel.error or AssertionLevel.warning", 17);
  EXPECT_THROW(parse_assertion("assert(x > , \"m\")", kAt), ModelError);  // the condition's own syntax error
}

}  // namespace
}  // namespace causeway::netlist
