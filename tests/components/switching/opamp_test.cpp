// IdealizedOpAmpLimited: its ideal-curve equations in the linear range and in
// both limits (ComponentHarness), and the inverting amplifier of
// examples/electrical/inverting_amplifier.yaml against the closed-loop gain
// and the clipping by hand.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "tests/components/component_harness.hpp"
#include "tests/components/switching/switching_simulation.hpp"

namespace causeway::components::testing {
namespace {

// Pins and the derived variables for input pins at (vp, vn), output at
// v_out with current i_out into the op amp, on the curve point s.
void set_state(ComponentHarness& h, double vp, double vn, double v_out, double i_out, double s) {
  h.set("in_p.v", vp);
  h.set("in_n.v", vn);
  h.set("in_p.i", 0.0);
  h.set("in_n.i", 0.0);
  h.set("out.v", v_out);
  h.set("out.i", i_out);
  h.set("vps", 15.0);
  h.set("vns", -15.0);
  h.set("v_in", vp - vn);
  h.set("v_out", v_out);
  h.set("p_in", 0.0);
  h.set("p_out", v_out * i_out);
  h.set("p_s", -v_out * i_out);
  h.set("i_s", -v_out * i_out / 30.0);
  h.set("s", s);
}

TEST(IdealizedOpAmpLimited, AmplifiesByV0InsideTheLimitsAndClipsOutside) {
  ComponentHarness h("ElectricalMagnetic.Analog.Ideal.IdealizedOpAmpLimited");
  EXPECT_EQ(h.parameter("V0").binding.value(), 15000.0);  // MSL 4.0 defaults
  EXPECT_EQ(h.parameter("Vps").binding.value(), 15.0);
  EXPECT_EQ(h.parameter("Vns").binding.value(), -15.0);
  // Linear: v_in = 0.4 mV gives v_out = 6 V, the curve point s = 6/15 = 0.4.
  set_state(h, 0.0004, 0.0, 6.0, -0.002, 0.4);
  EXPECT_LT(h.max_residual(), 1e-12);
  // Upper limit: v_in = 0.3 V (V0*v_in = 4500 V) gives v_out = Vps = 15 V;
  // s - 1 = v_in - Vps/V0 = 0.299 V.
  set_state(h, 0.3, 0.0, 15.0, 0.001, 1.0 + 0.3 - 0.001);
  EXPECT_LT(h.max_residual(), 1e-12);
  set_state(h, 0.3, 0.0, 14.0, 0.001, 1.0 + 0.3 - 0.001);
  EXPECT_NEAR(h.max_residual(), 1.0, 1e-12);  // any other output is off the curve
  // Lower limit: v_in = -2 V gives Vns = -15 V with s + 1 = -2 + 0.001.
  set_state(h, 0.0, 2.0, -15.0, 0.0, -1.0 - 2.0 + 0.001);
  EXPECT_LT(h.max_residual(), 1e-12);
  // The input draws no current.
  set_state(h, 0.0004, 0.0, 6.0, -0.002, 0.4);
  h.set("in_n.i", 1e-3);
  EXPECT_NEAR(h.max_residual(), 1e-3, 1e-15);
}

TEST(IdealizedOpAmpLimited, InvertingAmplifierHasGainMinusR2OverR1UntilItClips) {
  const SwitchingRun run = simulate_switching("examples/electrical/inverting_amplifier.yaml");
  const e2e::CsvTable& t = run.table;
  const double V0 = 15000, R1 = 1e3, R2 = 10e3, limit = 15;
  const double gain = -V0 * R2 / (R1 + R2 + V0 * R1);  // -9.99267, -R2/R1 for V0 -> infinity
  ASSERT_EQ(t.row_count(), 401u);
  int linear = 0, clipped = 0;
  for (std::size_t r = 0; r < t.row_count(); ++r) {
    const double source = t.value(r, "source.v"), v_out = t.value(r, "opAmp.v_out");
    const double ideal = gain * source;
    if (std::abs(ideal) < limit) {
      ++linear;
      EXPECT_NEAR(v_out, ideal, 1e-7) << "t = " << t.time(r);
      EXPECT_NEAR(t.value(r, "opAmp.v_in"), v_out / V0, 1e-12);  // virtual ground
    } else {
      ++clipped;
      // At the limit up to rounding of vps + (vps - vns)/2*(s - 1) with s ~ 1.
      EXPECT_NEAR(v_out, ideal > 0 ? limit : -limit, 1e-12) << "t = " << t.time(r);
    }
    // The supply delivers what leaves the output: p_s = -v_out*out.i, with
    // out.i = R2.i - load.i (node equation at the output).
    const double out_i = t.value(r, "R2.i") - t.value(r, "load.i");
    EXPECT_NEAR(t.value(r, "opAmp.out.i"), out_i, 1e-12);
    EXPECT_NEAR(t.value(r, "opAmp.p_s"), -v_out * out_i, 1e-12);
  }
  // |sin| > 15/(2*|gain|) = 0.75055 for 46.0 % of the time: 4.5958 ms of each 10 ms.
  EXPECT_GT(linear, 200);
  EXPECT_GT(clipped, 170);
  EXPECT_DOUBLE_EQ(t.value_at(5e-3, "opAmp.v_out"), -15.0);
  EXPECT_DOUBLE_EQ(t.value_at(15e-3, "opAmp.v_out"), 15.0);
  EXPECT_NEAR(t.value_at(1e-3, "opAmp.v_out"), gain * 2 * std::sin(0.1 * std::numbers::pi), 1e-7);
  EXPECT_NEAR(t.value_at(5e-3, "opAmp.v_in"), -(R2 * 2 - R1 * 15) / (R1 + R2), 1e-7);  // -0.4545
  // Entering and leaving each limit: 8 crossings of s = +-1 in 40 ms.
  EXPECT_GE(run.events, 8);
}

}  // namespace
}  // namespace causeway::components::testing
