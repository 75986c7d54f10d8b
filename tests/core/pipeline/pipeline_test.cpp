// Tests of core/pipeline/pipeline.cpp: build_model and simulate end to end on
// the RC step example, against its analytic solution.
#include "core/pipeline/pipeline.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/common/error.hpp"

namespace causeway::pipeline {
namespace {

const std::string kRcStep = std::string(CAUSEWAY_SOURCE_DIR) + "/examples/electrical/rc_step.yaml";

struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  int column(const std::string& name) const {
    for (std::size_t k = 0; k < header.size(); ++k)
      if (header[k] == name) return static_cast<int>(k);
    return -1;
  }
};

Csv read_csv(const std::string& path) {
  Csv csv;
  std::ifstream in(path);
  std::string line;
  if (!std::getline(in, line)) return csv;
  std::stringstream head(line);
  for (std::string cell; std::getline(head, cell, ',');) csv.header.push_back(cell);
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::vector<double> values;
    for (std::string cell; std::getline(row, cell, ',');) values.push_back(std::stod(cell));
    csv.rows.push_back(values);
  }
  return csv;
}

std::string temporary_csv(const std::string& stem) {
  return (std::filesystem::temp_directory_path() /
          (stem + "_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
           std::to_string(reinterpret_cast<std::uintptr_t>(&stem)) + ".csv"))
      .string();
}

// C.v = 10 (1 - exp(-(t - 1 ms)/tau)) after the step at 1 ms.
double rc_voltage(double t, double tau) {
  return t < 1e-3 ? 0.0 : 10.0 * (1.0 - std::exp(-(t - 1e-3) / tau));
}

const std::vector<double>* row_at(const Csv& csv, double t) {
  for (const auto& row : csv.rows)
    if (std::abs(row[0] - t) < 1e-12) return &row;
  return nullptr;
}

TEST(Pipeline, BuildModelAnalyzesTheRcStep) {
  BuiltModel model = build_model(kRcStep, {});
  EXPECT_EQ(model.instance.model_name, "RCStep");
  EXPECT_EQ(model.form.stats.components, 4);
  EXPECT_EQ(model.form.stats.states, 1);
  EXPECT_TRUE(model.raw.variables.empty());  // not kept unless asked
  bool has_derivative = false;
  for (const auto& [name, symbol] : model.declared)
    has_derivative = has_derivative || name == "der(C.v)";
  EXPECT_TRUE(has_derivative);
  BuiltModel raw = build_model(kRcStep, {}, /*keep_raw=*/true);
  EXPECT_EQ(raw.raw.variables.size(), raw.declared.size() - 1);  // all but der(C.v)
}

TEST(Pipeline, SimulateRcStepMatchesTheAnalyticSolution) {
  BuiltModel model = build_model(kRcStep, {});
  SimulationOptions options;
  options.output_file = temporary_csv("rc_step");
  options.progress = false;
  SimulationResult result = simulate(model, options);
  Csv csv = read_csv(options.output_file);
  std::filesystem::remove(options.output_file);
  EXPECT_EQ(csv.header, (std::vector<std::string>{"time", "C.v", "R.i"}));
  // 0 to 10 ms every 10 us, both ends included.
  EXPECT_EQ(result.rows, 1001);
  EXPECT_EQ(csv.rows.size(), 1001u);
  EXPECT_EQ(result.columns, 2);
  const int v = csv.column("C.v"), i = csv.column("R.i");
  for (double t : {5e-3, 2e-3, 10e-3}) {
    const auto* row = row_at(csv, t);
    ASSERT_NE(row, nullptr) << "no row at t = " << t;
    double expected = rc_voltage(t, 1e-3);
    EXPECT_NEAR((*row)[v], expected, 1e-5 * expected) << "C.v at t = " << t;
    EXPECT_NEAR((*row)[i], (10.0 - expected) / 1000.0, 1e-5 * 10.0 / 1000.0) << "R.i at t = " << t;
  }
  const auto* before = row_at(csv, 0.5e-3);
  ASSERT_NE(before, nullptr);
  EXPECT_NEAR((*before)[v], 0.0, 1e-9);
}

TEST(Pipeline, SetOverrideAndOutputPatternsReachTheResult) {
  BuiltModel model = build_model(kRcStep, {{"R0", "2000"}});
  SimulationOptions options;
  options.output_file = temporary_csv("rc_step_set");
  options.progress = false;
  options.outputs = {"C.*"};
  options.stop_time = 5e-3;
  simulate(model, options);
  Csv csv = read_csv(options.output_file);
  std::filesystem::remove(options.output_file);
  ASSERT_GE(csv.header.size(), 2u);
  EXPECT_EQ(csv.header[0], "time");
  for (std::size_t k = 1; k < csv.header.size(); ++k)
    EXPECT_EQ(csv.header[k].rfind("C.", 0), 0u) << csv.header[k];
  const int v = csv.column("C.v");
  ASSERT_GE(v, 0);
  ASSERT_FALSE(csv.rows.empty());
  EXPECT_NEAR(csv.rows.back()[0], 5e-3, 1e-12);
  double expected = rc_voltage(5e-3, 2e-3);  // tau = 2 kOhm * 1 uF
  EXPECT_NEAR(csv.rows.back()[v], expected, 1e-5 * expected);
}

// A parameter named in the outputs is a constant column with the value the
// run used (--set included), and the variables beside it are unchanged.
TEST(Pipeline, AParameterNamedAsAnOutputRecordsTheValueTheRunUsed) {
  BuiltModel model = build_model(kRcStep, {{"R0", "2000"}});
  SimulationOptions options;
  options.output_file = temporary_csv("rc_step_parameter");
  options.progress = false;
  options.outputs = {"R.R", "C.v"};
  options.stop_time = 5e-3;
  simulate(model, options);
  Csv csv = read_csv(options.output_file);
  std::filesystem::remove(options.output_file);
  ASSERT_EQ(csv.header, (std::vector<std::string>{"time", "R.R", "C.v"}));
  ASSERT_FALSE(csv.rows.empty());
  for (const auto& row : csv.rows) EXPECT_EQ(row[1], 2000.0) << "t = " << row[0];
  double expected = rc_voltage(5e-3, 2e-3);
  EXPECT_NEAR(csv.rows.back()[2], expected, 1e-5 * expected);
}

TEST(Pipeline, BadOutputPatternFailsBeforeIntegrating) {
  BuiltModel model = build_model(kRcStep, {});
  SimulationOptions options;
  options.output_file = temporary_csv("rc_step_bad");
  options.progress = false;
  options.outputs = {"C.vv"};
  EXPECT_THROW(simulate(model, options), ModelError);
  EXPECT_FALSE(std::filesystem::exists(options.output_file));
}

TEST(Pipeline, MissingFileIsAModelError) {
  EXPECT_THROW(build_model(std::string(CAUSEWAY_SOURCE_DIR) + "/examples/no_such_model.yaml", {}),
               ModelError);
}

}  // namespace
}  // namespace causeway::pipeline
