// RotationalEMF and DC_PermanentMagnet: the electromechanical coupling's
// residuals at known operating points, and the machine constant derived from
// the nominal values as in MSL.
#include <gtest/gtest.h>

#include <numbers>

#include "core/symbolic/analysis.hpp"
#include "tests/components/component_harness.hpp"

namespace causeway::components::testing {
namespace {

// A parameter's value from its binding, following bindings over other parameters.
double parameter_value(ComponentHarness& h, const std::string& name) {
  return symbolic::evaluate(h.parameter(name).binding, [&](symbolic::SymbolId id) {
    return parameter_value(h, symbolic::symbol_name(id));
  });
}

TEST(RotationalEMF, VoltageFromSpeedAndTorqueFromCurrent) {
  ComponentHarness h("ElectricalMagnetic.Analog.Basic.RotationalEMF");
  h.set("k", 0.5);
  double w = 20.0, i = 4.0;
  h.set("p.v", 10.0);
  h.set("n.v", 0.0);
  h.set("v", 10.0);  // k*w
  h.set("p.i", i);
  h.set("n.i", -i);
  h.set("i", i);
  h.set("flange.phi", 3.0);
  h.set("phi", 3.0);
  h.set("der(phi)", w);
  h.set("w", w);
  h.set("flange.tau", -2.0);  // -k*i: the EMF drives the flange
  EXPECT_NEAR(h.max_residual(), 0.0, 1e-14);
  // Electrical power in equals mechanical power out: v*i = -w*flange.tau.
  EXPECT_DOUBLE_EQ(10.0 * i, -w * -2.0);
  h.set("flange.tau", 2.0);
  EXPECT_NEAR(h.max_residual(), 4.0, 1e-14);
}

TEST(DC_PermanentMagnet, DefaultsAndDerivedConstantAreMsl) {
  ComponentHarness h("ElectricalMagnetic.Machines.DC_PermanentMagnet");
  EXPECT_DOUBLE_EQ(h.parameter("VaNominal").binding.value(), 100.0);
  EXPECT_DOUBLE_EQ(h.parameter("IaNominal").binding.value(), 100.0);
  EXPECT_NEAR(h.parameter("wNominal").binding.value(), 1425.0 * 2.0 * std::numbers::pi / 60.0,
              1e-12);
  EXPECT_DOUBLE_EQ(h.parameter("Ra").binding.value(), 0.05);
  EXPECT_DOUBLE_EQ(h.parameter("La").binding.value(), 0.0015);
  EXPECT_DOUBLE_EQ(h.parameter("Jr").binding.value(), 0.15);
  // k = (VaNominal - Ra*IaNominal)/wNominal = 95/(1425*2*pi/60) = 2/pi.
  EXPECT_NEAR(parameter_value(h, "ViNominal"), 95.0, 1e-12);
  double value = parameter_value(h, "k");
  EXPECT_NEAR(value, 2.0 / std::numbers::pi, 1e-12);
}

// Steady state at V = 100 V with a 50 N.m load: ia = tau/k, w = (V - Ra*ia)/k.
TEST(DC_PermanentMagnet, SteadyStateOperatingPointSatisfiesTheEquations) {
  ComponentHarness h("ElectricalMagnetic.Machines.DC_PermanentMagnet");
  double k = 2.0 / std::numbers::pi, V = 100.0, tau_load = 50.0;
  double ia = tau_load / k, w = (V - 0.05 * ia) / k;
  h.set("p.v", V);
  h.set("n.v", 0.0);
  h.set("va", V);
  h.set("p.i", ia);
  h.set("n.i", -ia);
  h.set("ia", ia);
  h.set("der(ia)", 0.0);
  h.set("vai", k * w);
  h.set("tauElectrical", tau_load);
  h.set("flange.phi", 12.0);
  h.set("phiMechanical", 12.0);
  h.set("der(phiMechanical)", w);
  h.set("wMechanical", w);
  h.set("der(wMechanical)", 0.0);
  h.set("flange.tau", -tau_load);  // the load takes tau_load from the shaft
  h.set("tauShaft", tau_load);
  EXPECT_NEAR(h.max_residual(), 0.0, 1e-9);
  h.set("der(wMechanical)", 1.0);  // no acceleration without a torque surplus
  EXPECT_NEAR(h.max_residual(), 0.15, 1e-9);
}

TEST(DC_PermanentMagnet, ArmatureResistanceFollowsTheOperationalTemperature) {
  ComponentHarness h("ElectricalMagnetic.Machines.DC_PermanentMagnet");
  // alpha20a = 0.004 1/K at TaRef = 20 degC; at 95 degC, Ra grows by 30 %.
  h.set("alpha20a", 0.004);
  h.set("TaOperational", 368.15);
  double k = 1.0, ia = 10.0;
  h.set("k", k);
  h.set("p.v", 0.65);
  h.set("n.v", 0.0);
  h.set("va", 0.65);  // 0.05*1.3*10 at standstill
  h.set("p.i", ia);
  h.set("n.i", -ia);
  h.set("ia", ia);
  h.set("der(ia)", 0.0);
  h.set("vai", 0.0);
  h.set("tauElectrical", k * ia);
  h.set("flange.phi", 0.0);
  h.set("phiMechanical", 0.0);
  h.set("der(phiMechanical)", 0.0);
  h.set("wMechanical", 0.0);
  h.set("der(wMechanical)", 0.0);
  h.set("flange.tau", -k * ia);
  h.set("tauShaft", k * ia);
  EXPECT_NEAR(h.max_residual(), 0.0, 1e-12);
}

}  // namespace
}  // namespace causeway::components::testing
