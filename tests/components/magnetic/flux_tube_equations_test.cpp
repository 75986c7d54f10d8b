// Equations of the FluxTubes interfaces, Basic, Sources and Sensors: every
// residual vanishes at values that satisfy the MSL 4.0 equations by hand, and
// a wrong value (sign or factor) leaves a residual.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "tests/components/component_harness.hpp"

namespace causeway::components::testing {
namespace {

const std::string kFluxTubes = "ElectricalMagnetic.Magnetic.FluxTubes.";

// port_p and port_n of a two-port with flux Phi entering port_p.
void two_port(ComponentHarness& h, double V_m_p, double V_m_n, double Phi) {
  h.set("port_p.V_m", V_m_p);
  h.set("port_n.V_m", V_m_n);
  h.set("port_p.Phi", Phi);
  h.set("port_n.Phi", -Phi);
}

TEST(MagneticGround, HoldsZeroMagneticPotential) {
  ComponentHarness h(kFluxTubes + "Basic.Ground");
  h.set("port.V_m", 0.0);
  h.set("port.Phi", 0.3);
  EXPECT_EQ(h.max_residual(), 0.0);
  h.set("port.V_m", 1.0);
  EXPECT_NEAR(h.max_residual(), 1.0, 1e-15);
}

TEST(ConstantReluctance, MagneticPotentialIsFluxTimesReluctance) {
  ComponentHarness h(kFluxTubes + "Basic.ConstantReluctance");
  EXPECT_EQ(h.equations().size(), 4u);
  h.set("R_m", 2.0e5);
  two_port(h, 7.0, 1.0, 3.0e-5);
  h.set("V_m", 6.0);
  h.set("Phi", 3.0e-5);
  EXPECT_NEAR(h.max_residual(), 0.0, 1e-12);
  h.set("V_m", -6.0);  // the flux flows from port_p (higher V_m) to port_n
  EXPECT_GT(h.max_residual(), 1.0);
}

TEST(ConstantReluctance, DefaultIsOnePerHenry) {
  ComponentHarness h(kFluxTubes + "Basic.ConstantReluctance");
  two_port(h, 2.0, 0.0, 2.0);
  h.set("V_m", 2.0);
  h.set("Phi", 2.0);
  EXPECT_NEAR(h.max_residual(), 0.0, 1e-15);
}

TEST(ConstantPermeance, FluxIsPermeanceTimesMagneticPotential) {
  ComponentHarness h(kFluxTubes + "Basic.ConstantPermeance");
  h.set("G_m", 4.0e-6);
  two_port(h, 10.0, 5.0, 2.0e-5);
  h.set("V_m", 5.0);
  h.set("Phi", 2.0e-5);
  EXPECT_NEAR(h.max_residual(), 0.0, 1e-15);
  h.set("Phi", 2.0e-4);
  EXPECT_GT(h.max_residual(), 1e-5);
}

// (1 - c)*R_m = c*R_mUsefulTot: c = 0.75, R_mUsefulTot = 2e5 → R_m = 6e5.
TEST(LeakageWithCoefficient, ReluctanceFollowsTheCouplingCoefficient) {
  ComponentHarness h(kFluxTubes + "Basic.LeakageWithCoefficient");
  h.set("c_usefulFlux", 0.75);
  h.set("R_mUsefulTot", 2.0e5);
  h.set("R_m", 6.0e5);
  h.set("G_m", 1.0 / 6.0e5);
  two_port(h, 12.0, 0.0, 2.0e-5);
  h.set("V_m", 12.0);
  h.set("Phi", 2.0e-5);
  EXPECT_NEAR(h.max_residual(), 0.0, 1e-9);
  h.set("R_m", 2.0e5 / 3.0);  // c/(1 - c) inverted
  EXPECT_GT(h.max_residual(), 1.0);
}

TEST(LeakageWithCoefficient, MslDefaultCouplingIs0_7) {
  ComponentHarness h(kFluxTubes + "Basic.LeakageWithCoefficient");
  EXPECT_TRUE(h.parameter("c_usefulFlux").binding.is_constant(0.7));
}

// N = 50 turns, i = 2 A: V_m = N*i = 100 A; v = -N*der(Phi).
TEST(ElectroMagneticConverter, AmpereAndFaradayLaws) {
  ComponentHarness h(kFluxTubes + "Basic.ElectroMagneticConverter");
  const double N = 50, i = 2.0, Phi = -4e-4, der_Phi = -0.1, v = -N * der_Phi;  // v = 5 V
  h.set("N", N);
  h.set("p.v", v + 1.0);
  h.set("n.v", 1.0);
  h.set("p.i", i);
  h.set("n.i", -i);
  h.set("v", v);
  h.set("i", i);
  two_port(h, N * i, 0.0, Phi);
  h.set("V_m", N * i);
  h.set("Phi", Phi);
  h.set("der(Phi)", der_Phi);
  h.set("Psi", N * Phi);
  h.set("L_stat", std::fabs(N * Phi / i));
  EXPECT_NEAR(h.max_residual(), 0.0, 1e-12);

  h.set("v", -v);  // Lenz's law: the sign of Faraday's law matters
  EXPECT_GT(h.max_residual(), 1.0);
}

TEST(ElectroMagneticConverter, CurrentStartsAtZeroAndIsAPreferredState) {
  ComponentHarness h(kFluxTubes + "Basic.ElectroMagneticConverter");
  const model::Variable* i = h.component().find_variable("i");
  ASSERT_NE(i, nullptr);
  ASSERT_TRUE(i->start.has_value());
  EXPECT_TRUE(i->start->is_constant(0.0));
  EXPECT_EQ(i->state_select, model::StateSelect::Prefer);
}

// L_stat is |Psi/eps| below eps = 100*DBL_EPSILON instead of dividing by zero.
TEST(ElectroMagneticConverter, StaticInductanceAtZeroCurrent) {
  ComponentHarness h(kFluxTubes + "Basic.ElectroMagneticConverter");
  h.set("N", 1.0);
  for (const char* name : {"p.v", "n.v", "p.i", "n.i", "v", "i", "V_m", "port_p.V_m", "port_n.V_m",
                           "port_p.Phi", "port_n.Phi", "Phi", "der(Phi)", "Psi"})
    h.set(name, 0.0);
  h.set("L_stat", 0.0);
  EXPECT_EQ(h.max_residual(), 0.0);
}

TEST(ConstantMagneticPotentialDifference, ImposesV_m) {
  ComponentHarness h(kFluxTubes + "Sources.ConstantMagneticPotentialDifference");
  h.set("V_m", 150.0);
  two_port(h, 150.0, 0.0, 1e-3);
  h.set("Phi", 1e-3);
  EXPECT_NEAR(h.max_residual(), 0.0, 1e-15);
  h.set("port_p.V_m", -150.0);
  EXPECT_NEAR(h.max_residual(), 300.0, 1e-12);
}

TEST(ConstantMagneticFlux, ImposesTheFluxThroughPort_p) {
  ComponentHarness h(kFluxTubes + "Sources.ConstantMagneticFlux");
  EXPECT_TRUE(h.parameter("Phi").binding.is_constant(1.0));
  h.set("Phi", 2e-3);
  two_port(h, 3.0, 10.0, 2e-3);
  h.set("V_m", -7.0);
  EXPECT_NEAR(h.max_residual(), 0.0, 1e-15);
  two_port(h, 3.0, 10.0, -2e-3);
  EXPECT_NEAR(h.max_residual(), 4e-3, 1e-15);
}

TEST(SignalMagneticFlux, FluxIsTheInputSignal) {
  ComponentHarness h(kFluxTubes + "Sources.SignalMagneticFlux");
  EXPECT_EQ(h.connector_flow_and_input_count(), 3);  // two flows and the input Phi
  h.set("Phi", 5e-4);
  two_port(h, 1.0, 0.5, 5e-4);
  h.set("V_m", 0.5);
  EXPECT_NEAR(h.max_residual(), 0.0, 1e-15);
}

TEST(MagneticFluxSensor, MeasuresFluxWithoutPotentialDrop) {
  ComponentHarness h(kFluxTubes + "Sensors.MagneticFluxSensor");
  h.set("Phi", -3e-4);
  two_port(h, 4.0, 4.0, -3e-4);
  EXPECT_NEAR(h.max_residual(), 0.0, 1e-15);
  h.set("port_n.V_m", 3.0);
  EXPECT_NEAR(h.max_residual(), 1.0, 1e-15);
}

TEST(MagneticPotentialDifferenceSensor, MeasuresV_mWithoutFlux) {
  ComponentHarness h(kFluxTubes + "Sensors.MagneticPotentialDifferenceSensor");
  h.set("V_m", 25.0);
  h.set("Phi", 0.0);
  two_port(h, 30.0, 5.0, 0.0);
  EXPECT_NEAR(h.max_residual(), 0.0, 1e-15);
  h.set("Phi", 1e-3);
  two_port(h, 30.0, 5.0, 1e-3);
  EXPECT_NEAR(h.max_residual(), 1e-3, 1e-15);  // Phi = 0 is violated
}

}  // namespace
}  // namespace causeway::components::testing
