// assert() end to end (examples/reference/assertions.yaml): an RC charge
// C.v = 10 (1 - exp(-t/RC)), RC = 1 ms, watched by a warning at 2 V and an
// error at Vmax. The instants are located as events: -RC ln(0.8) and
// -RC ln(1 - Vmax/10).
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/common/error.hpp"
#include "core/model/equation.hpp"
#include "core/pipeline/pipeline.hpp"
#include "core/solve/solver_error.hpp"

namespace causeway::pipeline {
namespace {

const std::string kAssertions = std::string(CAUSEWAY_SOURCE_DIR) + "/examples/reference/assertions.yaml";
constexpr double kRC = 1e-3;

struct WatchedRun {
  std::vector<std::string> notes;
  std::string csv;
};

SimulationOptions options_for(WatchedRun& run, const std::string& stem) {
  SimulationOptions options;
  run.csv = (std::filesystem::temp_directory_path() / (stem + "_" + std::to_string(::getpid()) + ".csv")).string();
  options.output_file = run.csv;
  options.progress = false;
  options.note = [&run](const std::string& note) { run.notes.push_back(note); };
  return options;
}

double time_in(const std::string& message) {
  return std::stod(message.substr(message.find("t = ") + 4));
}

std::vector<std::string> lines_of(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

TEST(Assertions, AWarningIsReportedOnceAtTheInstantItFailsAndTheRunGoesOn) {
  BuiltModel model = build_model(kAssertions, {});
  WatchedRun run;
  SimulationOptions options = options_for(run, "assert_warning");
  SimulationResult result = simulate(model, options);
  std::filesystem::remove(run.csv);
  EXPECT_EQ(result.rows, 51);
  ASSERT_EQ(run.notes.size(), 1u);
  EXPECT_NE(run.notes[0].find("capacitor above 2 V (assert(C.v < 2)"), std::string::npos) << run.notes[0];
  EXPECT_NE(run.notes[0].find("assertions.yaml:30:5"), std::string::npos) << run.notes[0];
  EXPECT_NEAR(time_in(run.notes[0]), -kRC * std::log(0.8), 1e-9);  // 0.2231 ms
}

TEST(Assertions, AnErrorStopsTheRunAtItsInstantAndKeepsTheRowsBefore) {
  BuiltModel model = build_model(kAssertions, {{"Vmax", "5"}});
  WatchedRun run;
  SimulationOptions options = options_for(run, "assert_error");
  try {
    simulate(model, options);
    FAIL() << "expected the assertion to stop the run";
  } catch (const solve::SolverError& e) {
    EXPECT_NEAR(e.time, -kRC * std::log(0.5), 1e-9);  // 0.6931 ms
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("stopped at t = 0.000693147 s: assertion failed: capacitor voltage above Vmax", 0), 0u)
        << what;
  }
  const std::vector<std::string> lines = lines_of(run.csv);
  std::filesystem::remove(run.csv);
  ASSERT_EQ(lines.size(), 8u);  // the header, then t = 0 ... 0.6 ms
  EXPECT_EQ(lines.back().rfind("6e-04,", 0), 0u) << lines.back();
  const double v = std::stod(lines.back().substr(6));
  EXPECT_NEAR(v, 10 * (1 - std::exp(-0.6)), 1e-5);
}

TEST(Assertions, AnErrorViolatedAtTheStartIsAModelErrorAtItsLine) {
  BuiltModel model = build_model(kAssertions, {{"Vmax", "-1"}});
  WatchedRun run;
  SimulationOptions options = options_for(run, "assert_start");
  try {
    simulate(model, options);
    FAIL() << "expected a ModelError";
  } catch (const ModelError& e) {
    EXPECT_NE(e.message().find("assertion failed at the start: capacitor voltage above Vmax"), std::string::npos)
        << e.message();
    EXPECT_EQ(e.where().line, 29);
  }
  std::filesystem::remove(run.csv);
}

// A C++ component states an assertion through Equations::add_assert: a when
// clause on the violation that carries the message.
TEST(Assertions, ComponentsAddThemThroughTheEquationsApi) {
  model::Equations eq;
  const symbolic::Expr x = symbolic::Expr::symbol(symbolic::new_symbol("x"));
  eq.add_assert(symbolic::Expr::create(symbolic::Op::Gt, {x, symbolic::Expr(0.0)}), "x must be positive", true);
  ASSERT_EQ(eq.whens().size(), 1u);
  const model::WhenClause& clause = eq.whens()[0];
  EXPECT_EQ(clause.condition.op(), symbolic::Op::Not);
  EXPECT_EQ(clause.condition.arg(0).op(), symbolic::Op::Gt);
  ASSERT_TRUE(clause.assertion);
  EXPECT_EQ(clause.assertion->message, "x must be positive");
  EXPECT_TRUE(clause.assertion->warning);
  EXPECT_TRUE(clause.equations.empty());
}

}  // namespace
}  // namespace causeway::pipeline
