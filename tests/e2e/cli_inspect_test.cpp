// End-to-end: the inspecting subcommands `check`, `flatten`, `list` and `info`
// (NETLIST.md section 3) print the right counts and declarations.
#include <gtest/gtest.h>

#include <sstream>

#include "tests/e2e/cli_runner.hpp"

namespace causeway::e2e {
namespace {

const char* const kRcStep = "examples/electrical/rc_step.yaml";
const char* const kPendulum = "examples/mechanics/pendulum_cartesian.yaml";

// The integer after "LABEL:" (or "LABEL (...):") on a line of `check`'s output; -1 if absent.
int check_count(const std::string& output, const std::string& label) {
  std::istringstream lines(output);
  std::string line;
  while (std::getline(lines, line)) {
    auto colon = line.find(':');
    if (colon == std::string::npos) continue;
    std::string name = line.substr(0, colon);
    name.erase(0, name.find_first_not_of(' '));
    if (name == label || name.rfind(label + " (", 0) == 0) return std::stoi(line.substr(colon + 1));
  }
  return -1;
}

// Lines between `equation` and `initial equation` / `end` in a flattened listing.
int flat_equation_count(const std::string& listing) {
  std::istringstream lines(listing);
  std::string line;
  int count = 0;
  bool inside = false;
  while (std::getline(lines, line)) {
    if (line == "equation") {
      inside = true;
    } else if (line == "initial equation" || line.rfind("end ", 0) == 0) {
      inside = false;
    } else if (inside && line.find(';') != std::string::npos) {
      ++count;
    }
  }
  return count;
}

int count_occurrences(const std::string& text, const std::string& what) {
  int n = 0;
  for (auto pos = text.find(what); pos != std::string::npos; pos = text.find(what, pos + 1)) ++n;
  return n;
}

TEST(CheckCommand, PendulumIsIndexThree) {
  auto cli = run_causeway({"check", source_path(kPendulum)}, fresh_temp_dir());
  ASSERT_EQ(cli.exit_status, 0) << cli.err;
  EXPECT_EQ(check_count(cli.out, "components"), 0) << cli.out;  // model-level equations only
  EXPECT_EQ(check_count(cli.out, "equations"), 5) << cli.out;
  EXPECT_EQ(check_count(cli.out, "unknowns"), 5) << cli.out;
  EXPECT_EQ(check_count(cli.out, "eliminated aliases"), 0) << cli.out;
  // Pantelides: the constraint twice, der(x) = vx and der(y) = vy once.
  EXPECT_EQ(check_count(cli.out, "differentiated equations"), 4) << cli.out;
  // One dummy derivative per differentiated equation (Mattsson-Söderlind).
  EXPECT_EQ(check_count(cli.out, "dummy derivatives"), 4) << cli.out;
  EXPECT_EQ(check_count(cli.out, "structural index"), 3) << cli.out;
  EXPECT_EQ(check_count(cli.out, "states"), 2) << cli.out;  // two degrees of freedom: x, vx
  // F, der(vx), der(vy) are coupled through the acceleration-level constraint.
  int loop = check_count(cli.out, "largest algebraic loop");
  EXPECT_GE(loop, 3) << cli.out;
  EXPECT_LE(loop, 9) << cli.out;
}

TEST(CheckCommand, RcStepCountsAddUp) {
  const auto dir = fresh_temp_dir();
  auto cli = run_causeway({"check", source_path(kRcStep)}, dir);
  ASSERT_EQ(cli.exit_status, 0) << cli.err;
  EXPECT_EQ(check_count(cli.out, "components"), 4) << cli.out;
  EXPECT_EQ(check_count(cli.out, "states"), 1) << cli.out;
  EXPECT_EQ(check_count(cli.out, "differentiated equations"), 0) << cli.out;
  EXPECT_EQ(check_count(cli.out, "dummy derivatives"), 0) << cli.out;
  EXPECT_EQ(check_count(cli.out, "structural index"), 1)
      << cli.out;  // a DAE with algebraic equations
  EXPECT_EQ(check_count(cli.out, "largest algebraic loop"), 1) << cli.out;
  int equations = check_count(cli.out, "equations"),
      aliases = check_count(cli.out, "eliminated aliases");
  EXPECT_EQ(equations, check_count(cli.out, "unknowns")) << cli.out;
  EXPECT_GT(aliases, 0) << cli.out;
  // Before simplification: 15 component equations (V 4, R 6, C 4, G 1) and
  // 7 connection equations ({V.p, R.p}: 2, {R.n, C.p}: 2, {C.n, V.n, G.p}: 3).
  auto raw = run_causeway({"flatten", "--raw", source_path(kRcStep)}, dir);
  ASSERT_EQ(raw.exit_status, 0) << raw.err;
  EXPECT_EQ(flat_equation_count(raw.out), 22) << raw.out;
  EXPECT_EQ(equations + aliases, 22) << cli.out;
}

TEST(FlattenCommand, RawListingHasComponentAndConnectionEquations) {
  auto cli = run_causeway({"flatten", "--raw", source_path(kRcStep)}, fresh_temp_dir());
  ASSERT_EQ(cli.exit_status, 0) << cli.err;
  EXPECT_NE(cli.out.find("C.C*der(C.v) = C.i;"), std::string::npos) << cli.out;
  EXPECT_NE(cli.out.find("V.p.v = R.p.v;"), std::string::npos) << cli.out;
  EXPECT_NE(cli.out.find("C.n.i + V.n.i + G.p.i = 0;"), std::string::npos) << cli.out;
  EXPECT_NE(cli.out.find("G.p.v = 0;"), std::string::npos) << cli.out;
  EXPECT_NE(cli.out.find("initial equation"), std::string::npos) << cli.out;
}

TEST(FlattenCommand, SimplifiedListingMatchesCheck) {
  const auto dir = fresh_temp_dir();
  auto flat = run_causeway({"flatten", source_path(kRcStep)}, dir);
  auto check = run_causeway({"check", source_path(kRcStep)}, dir);
  ASSERT_EQ(flat.exit_status, 0) << flat.err;
  ASSERT_EQ(check.exit_status, 0) << check.err;
  EXPECT_EQ(flat_equation_count(flat.out), check_count(check.out, "equations")) << flat.out;
  EXPECT_NE(flat.out.find("der(C.v)"), std::string::npos) << flat.out;  // the state survives
  EXPECT_LT(flat_equation_count(flat.out), 22);
  // Each eliminated alias is listed as a comment "//   NAME = VALUE".
  EXPECT_EQ(count_occurrences(flat.out, "\n//   "), check_count(check.out, "eliminated aliases"))
      << flat.out;
}

TEST(FlattenCommand, PendulumEquationsAreThoseOfTheNetlist) {
  auto cli = run_causeway({"flatten", source_path(kPendulum)}, fresh_temp_dir());
  ASSERT_EQ(cli.exit_status, 0) << cli.err;
  EXPECT_EQ(flat_equation_count(cli.out), 5) << cli.out;
  EXPECT_NE(cli.out.find("der(x) = vx;"), std::string::npos) << cli.out;
}

TEST(ListCommand, ShowsTypesWithDescriptions) {
  auto cli = run_causeway({"list"}, fresh_temp_dir());
  ASSERT_EQ(cli.exit_status, 0) << cli.err;
  std::istringstream lines(cli.out);
  std::string line, resistor_line;
  while (std::getline(lines, line))
    if (line.rfind("ElectricalMagnetic.Analog.Basic.Resistor ", 0) == 0) resistor_line = line;
  ASSERT_FALSE(resistor_line.empty()) << cli.out;
  EXPECT_NE(resistor_line.find("resistor"), std::string::npos) << resistor_line;
  for (const char* type :
       {"ElectricalMagnetic.Analog.Basic.Capacitor", "ElectricalMagnetic.Analog.Basic.Ground",
        "ElectricalMagnetic.Analog.Sources.StepVoltage", "Blocks.Math.Gain", "Blocks.Sources.Sine"})
    EXPECT_NE(cli.out.find(type), std::string::npos) << type;
}

TEST(ListCommand, PatternFiltersTheTypes) {
  auto cli = run_causeway({"list", "Analog.Basic"}, fresh_temp_dir());
  ASSERT_EQ(cli.exit_status, 0) << cli.err;
  EXPECT_NE(cli.out.find("ElectricalMagnetic.Analog.Basic.Inductor"), std::string::npos) << cli.out;
  EXPECT_EQ(cli.out.find("Blocks."), std::string::npos) << cli.out;
  EXPECT_EQ(cli.out.find("Sources."), std::string::npos) << cli.out;
}

TEST(InfoCommand, ResistorHasParameterRInOhm) {
  auto cli = run_causeway({"info", "Resistor"}, fresh_temp_dir());
  ASSERT_EQ(cli.exit_status, 0) << cli.err;
  EXPECT_NE(cli.out.find("ElectricalMagnetic.Analog.Basic.Resistor"), std::string::npos) << cli.out;
  std::istringstream lines(cli.out);
  std::string line;
  bool found_r = false;
  while (std::getline(lines, line))
    if (line.rfind("  R ", 0) == 0) found_r = line.find("Ohm") != std::string::npos;
  EXPECT_TRUE(found_r) << "no line for parameter R with unit Ohm:\n" << cli.out;
  EXPECT_NE(cli.out.find("v = R_actual*i"), std::string::npos) << cli.out;
}

TEST(InfoCommand, ConnectorsNameTheirType) {
  auto cli = run_causeway({"info", "Resistor"}, fresh_temp_dir());
  ASSERT_EQ(cli.exit_status, 0) << cli.err;
  auto section = cli.out.substr(0, cli.out.find("parameters:"));
  if (section.find("Pin") == std::string::npos)
    ADD_FAILURE() << "`causeway info Resistor` lists connectors p and n without their type "
                    "(expected ElectricalMagnetic.Analog.Interfaces.Pin):\n"
                 << section;
  EXPECT_EQ(count_occurrences(section, "Pin"), 2) << section;
}

TEST(InfoCommand, UnknownTypeSuggestsClosestNames) {
  auto cli = run_causeway({"info", "Capacitr"}, fresh_temp_dir());
  EXPECT_EQ(cli.exit_status, 1) << cli.err;
  EXPECT_NE(cli.err.find("Capacitor"), std::string::npos) << cli.err;
}

}  // namespace
}  // namespace causeway::e2e
