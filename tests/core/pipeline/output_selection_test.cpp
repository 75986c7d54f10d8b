// Tests of core/pipeline/output_selection.cpp: exact names and `*` patterns,
// in declaration order, with hints for patterns that match nothing.
#include "core/pipeline/output_selection.hpp"

#include <gtest/gtest.h>

#include "core/common/error.hpp"

namespace causeway::pipeline {
namespace {

TEST(GlobMatch, StarMatchesAnyRunIncludingDotsAndBrackets) {
  EXPECT_TRUE(glob_match("cell[*].C.v", "cell[12].C.v"));
  EXPECT_TRUE(glob_match("*.T", "heater.port.T"));
  EXPECT_TRUE(glob_match("*", "anything"));
  EXPECT_TRUE(glob_match("*", ""));
  EXPECT_TRUE(glob_match("R.*", "R."));
  EXPECT_TRUE(glob_match("a*b*c", "aXXbYYc"));
  EXPECT_TRUE(glob_match("a*b*c", "abbbc"));
  EXPECT_TRUE(glob_match("**v", "C.v"));
  EXPECT_TRUE(glob_match("exact", "exact"));
  EXPECT_FALSE(glob_match("cell[*].C.v", "cell[1].C.i"));
  EXPECT_FALSE(glob_match("*.T", "T"));
  EXPECT_FALSE(glob_match("a*b*c", "aXXbYY"));
  EXPECT_FALSE(glob_match("exact", "exactly"));
  EXPECT_FALSE(glob_match("", "x"));
}

std::vector<std::pair<std::string, symbolic::SymbolId>> available() {
  return {{"V.v", 1}, {"R.v", 2}, {"R.i", 3}, {"C.v", 4}, {"C.i", 5}, {"der(C.v)", 6}};
}

std::vector<std::string> names(const std::vector<SelectedOutput>& selected) {
  std::vector<std::string> out;
  for (const auto& s : selected) out.push_back(s.name);
  return out;
}

TEST(SelectOutputs, NoPatternsSelectsEverythingInDeclarationOrder) {
  auto selected = select_outputs({}, available());
  EXPECT_EQ(names(selected),
            (std::vector<std::string>{"V.v", "R.v", "R.i", "C.v", "C.i", "der(C.v)"}));
  EXPECT_EQ(selected[3].symbol, 4u);
}

TEST(SelectOutputs, PatternsInTheirOrderEachExpandedInDeclarationOrder) {
  auto selected = select_outputs({"C.v", "*.v", "R.*"}, available());
  // C.v first (given first); *.v adds V.v and R.v (C.v once); R.* adds R.i.
  EXPECT_EQ(names(selected), (std::vector<std::string>{"C.v", "V.v", "R.v", "R.i"}));
  EXPECT_EQ(selected[0].symbol, 4u);
}

TEST(SelectOutputs, DerivativesAreSelectableByName) {
  EXPECT_EQ(names(select_outputs({"der(C.v)"}, available())),
            (std::vector<std::string>{"der(C.v)"}));
  EXPECT_EQ(names(select_outputs({"der(*)"}, available())), (std::vector<std::string>{"der(C.v)"}));
}

TEST(SelectOutputs, PatternMatchingNothingSuggestsTheClosestNames) {
  try {
    select_outputs({"C.v", "R.vv"}, available());
    FAIL() << "expected a ModelError";
  } catch (const ModelError& e) {
    EXPECT_NE(e.message().find("output 'R.vv' matches no variable or parameter; did you mean R.v"),
              std::string::npos)
        << e.message();
  }
  EXPECT_THROW(select_outputs({"L.*"}, available()), ModelError);
}

TEST(SelectOutputs, AParameterNamedExactlyIsAColumnButPatternsSkipParameters) {
  const NamedSymbols parameters = {{"R.R", 7}, {"C.C", 8}};
  auto selected = select_outputs({"C.v", "R.R"}, available(), parameters);
  EXPECT_EQ(names(selected), (std::vector<std::string>{"C.v", "R.R"}));
  EXPECT_EQ(selected[1].symbol, 7u);
  // R.* stays the variables R.v and R.i; C.C named exactly comes once.
  EXPECT_EQ(names(select_outputs({"R.*", "C.C", "C.C"}, available(), parameters)),
            (std::vector<std::string>{"R.v", "R.i", "C.C"}));
  EXPECT_THROW(select_outputs({"*.R"}, available(), parameters), ModelError);
  try {
    select_outputs({"R.RR"}, available(), parameters);
    FAIL() << "expected a ModelError";
  } catch (const ModelError& e) {
    EXPECT_NE(e.message().find("did you mean R.R"), std::string::npos) << e.message();
  }
}

}  // namespace
}  // namespace causeway::pipeline
