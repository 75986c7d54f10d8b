// End to end: the netlists of examples/magnetic/ (and one test netlist) simulated through the
// pipeline, compared with the analytic inductor L = N^2/R_m and with the
// material's B-H relation B = mu_0*mu_rApprox(B)*H at every output row.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>

#include "core/pipeline/pipeline.hpp"
#include "tests/components/magnetic/mu_r_reference.hpp"
#include "tests/e2e/csv_table.hpp"

namespace causeway::components::testing {
namespace {

namespace fs = std::filesystem;
using std::numbers::pi;

// Simulates the netlist at `relative_path` of the source tree into a temp CSV
// and reads it back.
e2e::CsvTable simulate_netlist(const std::string& relative_path) {
  const fs::path netlist = fs::path(CAUSEWAY_SOURCE_DIR) / relative_path;
  const fs::path result = fs::temp_directory_path() / ("causeway_" + netlist.stem().string() + "_" +
                                                       std::to_string(::getpid()) + ".csv");
  pipeline::BuiltModel model = pipeline::build_model(netlist.string(), {});
  pipeline::SimulationOptions options;
  options.output_file = result.string();
  options.progress = false;
  pipeline::simulate(model, options);
  e2e::CsvTable table = e2e::CsvTable::read(result);
  fs::remove(result);
  return table;
}

e2e::CsvTable simulate_example(const std::string& name) {
  return simulate_netlist("examples/magnetic/" + name + ".yaml");
}

// coil_inductance.yaml: N = 100, R_m = 1e6 1/H, R = 10 Ohm, 10 V step at t = 0.
constexpr double kTurns = 100, kReluctance = 1e6, kResistance = 10, kStep = 10;
constexpr double kInductance = kTurns * kTurns / kReluctance;  // 10 mH

TEST(CoilInductanceExample, CurrentRisesWithTauLOverR) {
  e2e::CsvTable table = simulate_example("coil_inductance");
  ASSERT_EQ(table.row_count(), 501u);
  const double tau = kInductance / kResistance, I_final = kStep / kResistance;
  for (size_t row = 0; row < table.row_count(); ++row) {
    const double t = table.time(row);
    const double i = I_final * (1.0 - std::exp(-t / tau));
    EXPECT_NEAR(table.value(row, "coil.i"), i, 1e-5 * I_final) << "t = " << t;
    EXPECT_NEAR(table.value(row, "coil.v"), kStep * std::exp(-t / tau), 1e-4 * kStep)
        << "t = " << t;
    // The flux through the reluctance is N*i/R_m.
    EXPECT_NEAR(table.value(row, "core.Phi"), kTurns * table.value(row, "coil.i") / kReluctance,
                1e-12);
  }
  EXPECT_NEAR(table.value_at(1e-3, "coil.i"), 0.6321206, 1e-5);
}

// The inductance read back from the current rise, i = V/R*(1 - exp(-t*R/L)),
// at every row before the current settles, is N^2/R_m.
TEST(CoilInductanceExample, InductanceFromTheCurrentRiseIsNSquaredOverR_m) {
  e2e::CsvTable table = simulate_example("coil_inductance");
  int rows_used = 0;
  for (size_t row = 1; row < table.row_count(); ++row) {
    const double t = table.time(row), i = table.value(row, "coil.i");
    if (i > 0.95 * kStep / kResistance) break;
    const double L = -kResistance * t / std::log(1.0 - i * kResistance / kStep);
    EXPECT_NEAR(L, kInductance, 1e-3 * kInductance) << "t = " << t;
    EXPECT_NEAR(table.value(row, "coil.L_stat"), kInductance, 1e-6 * kInductance);
    ++rows_used;
  }
  EXPECT_GT(rows_used, 250);
}

// saturable_inductor.yaml: core l = 0.1 m, r_o = 10 mm, M350-50A; coil N = 200,
// 32 V cosine at 50 Hz.
constexpr double kLength = 0.1, kArea = pi * 0.01 * 0.01;

TEST(SaturableInductorExample, EveryRowLiesOnTheMaterialBHCurve) {
  e2e::CsvTable table = simulate_example("saturable_inductor");
  ASSERT_EQ(table.row_count(), 401u);
  double largest_B = 0.0;
  for (size_t row = 0; row < table.row_count(); ++row) {
    const double B = table.value(row, "core.Phi") / kArea;
    const double H = table.value(row, "core.V_m") / kLength;
    EXPECT_NEAR(table.value(row, "core.B"), B, 1e-9);
    EXPECT_NEAR(table.value(row, "core.H"), H, 1e-6 * (1.0 + std::fabs(H)));
    EXPECT_NEAR(B, kMu0 * reference_mu_r(B, kM350_50A) * H, 1e-7 * (1.0 + std::fabs(B)))
        << "t = " << table.time(row);
    largest_B = std::max(largest_B, std::fabs(B));
  }
  // The core is driven well into saturation (B_myMax = 1.16 T).
  EXPECT_GT(largest_B, 1.5);
  EXPECT_LT(largest_B, 1.7);
}

// The core flux is the integral of the coil voltage: V/(N*w)*sin(w*t), up to
// the small resistive drop.
TEST(SaturableInductorExample, FluxIsTheVoltageIntegral) {
  e2e::CsvTable table = simulate_example("saturable_inductor");
  const double w = 2 * pi * 50, peak = 32.0 / (200 * w);
  for (size_t row = 0; row < table.row_count(); ++row) {
    const double t = table.time(row);
    EXPECT_NEAR(table.value(row, "core.Phi"), peak * std::sin(w * t), 0.02 * peak) << "t = " << t;
  }
  // Saturation: the current at the flux peak is far above the current at
  // half the peak flux, unlike a linear inductor's factor 2.
  const double i_peak = std::fabs(table.value_at(5e-3, "coil.i"));
  const double i_half = std::fabs(table.value_at(1.0 / 50 / 12, "coil.i"));  // sin = 1/2
  EXPECT_GT(i_peak, 20 * i_half);
}

// tests/components/magnetic/linear_core_sensors.yaml: a linear Cuboid core,
// L = N^2*mu_0*mu_rConst*A/l, with both magnetic sensors in the loop.
TEST(LinearCoreNetlist, CuboidInductanceAndSensors) {
  e2e::CsvTable table = simulate_netlist("tests/components/magnetic/linear_core_sensors.yaml");
  ASSERT_EQ(table.row_count(), 501u);
  const double N = 50, mu_r = 2000, l = 0.1, A = 0.02 * 0.02, R = 1, V = 1;
  const double R_m = l / (kMu0 * mu_r * A), L = N * N / R_m, tau = L / R;
  for (size_t row = 0; row < table.row_count(); ++row) {
    const double t = table.time(row), i = table.value(row, "coil.i");
    EXPECT_NEAR(i, V / R * (1.0 - std::exp(-t / tau)), 1e-5) << "t = " << t;
    EXPECT_NEAR(table.value(row, "core.R_m"), R_m, 1e-9 * R_m);
    EXPECT_NEAR(table.value(row, "core.mu_r"), mu_r, 1e-12);  // nonLinearPermeability = false
    EXPECT_NEAR(table.value(row, "core.Phi"), N * i / R_m, 1e-12);
    EXPECT_NEAR(table.value(row, "fluxSensor.Phi"), table.value(row, "core.Phi"), 1e-15);
    EXPECT_NEAR(table.value(row, "potentialSensor.V_m"), N * i, 1e-9);
  }
}

}  // namespace
}  // namespace causeway::components::testing
