// Library components in small circuits, flattened with their connection
// equations: the flat system is square, and every residual vanishes at the
// known solution, which pins down each sign convention (flows into the
// component, OnePort i from p to n, source and sensor orientation).
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <unordered_map>

#include "core/flatten/flatten.hpp"
#include "core/model/registry.hpp"
#include "core/symbolic/analysis.hpp"

namespace causeway::components::testing {
namespace {

class Circuit {
 public:
  model::Component& add(const std::string& name, const std::string& type) {
    return root_.add_child(name, model::Registry::global().create(type));
  }
  void set_parameter(const std::string& component, const std::string& name, double value) {
    root_.find_child(component)->find_parameter(name)->binding = value;
  }
  // connect({"V.p", "R.p"}): one connection set.
  void connect(std::initializer_list<std::string> connectors) {
    model::Connection connection;
    for (const std::string& path : connectors) {
      auto dot = path.find('.');
      connection.connectors.push_back(
          root_.find_child(path.substr(0, dot))->find_child(path.substr(dot + 1)));
    }
    root_.add_connection(connection);
  }
  flatten::FlatSystem flatten() { return flatten::flatten(root_, "test"); }

 private:
  model::Component root_;
};

// Largest |residual| of `flat` at the variable values `values` (by name,
// derivatives as "der(x)") and time `time`; parameters take their values.
double max_residual(const flatten::FlatSystem& flat, const std::map<std::string, double>& values,
                    double time) {
  std::unordered_map<symbolic::SymbolId, double> parameter_value;
  for (const auto& p : flat.parameters) parameter_value[p.symbol] = p.value;
  auto value_of = [&](symbolic::SymbolId id) {
    if (auto it = parameter_value.find(id); it != parameter_value.end()) return it->second;
    auto it = values.find(symbolic::symbol_name(id));
    if (it == values.end())
      throw std::invalid_argument("no value for " + symbolic::symbol_name(id));
    return it->second;
  };
  double largest = 0.0;
  for (const auto& e : flat.equations) {
    symbolic::Expr residual = symbolic::rewrite(
        e.residual(), [](const symbolic::Expr& n) -> std::optional<symbolic::Expr> {
          if (n.op() != symbolic::Op::Der) return std::nullopt;
          return symbolic::Expr::symbol(
              symbolic::new_symbol("der(" + symbolic::symbol_name(n.arg(0).symbol_id()) + ")"));
        });
    largest = std::max(largest, std::fabs(symbolic::evaluate(residual, value_of, time)));
  }
  return largest;
}

// Pin and port values of a one-port `name` between potentials vp and vn
// carrying current i from p to n.
void one_port(std::map<std::string, double>& values, const std::string& name, double vp, double vn,
              double i) {
  values[name + ".p.v"] = vp;
  values[name + ".n.v"] = vn;
  values[name + ".v"] = vp - vn;
  values[name + ".p.i"] = i;
  values[name + ".n.i"] = -i;
  values[name + ".i"] = i;
}

// The RCStep netlist of NETLIST.md section 1 and its analytic solution.
class RCStepCircuit : public ::testing::Test {
 protected:
  void SetUp() override {
    circuit.add("V", "ElectricalMagnetic.Analog.Sources.StepVoltage");
    circuit.add("R", "ElectricalMagnetic.Analog.Basic.Resistor");
    circuit.add("C", "ElectricalMagnetic.Analog.Basic.Capacitor");
    circuit.add("G", "ElectricalMagnetic.Analog.Basic.Ground");
    circuit.set_parameter("V", "V", 10.0);
    circuit.set_parameter("V", "startTime", 1e-3);
    circuit.set_parameter("R", "R", 1e3);
    circuit.set_parameter("C", "C", 1e-6);
    circuit.connect({"V.p", "R.p"});
    circuit.connect({"R.n", "C.p"});
    circuit.connect({"C.n", "V.n", "G.p"});
    flat = circuit.flatten();
  }

  // C.v = 10*(1 - exp(-(t - 1 ms)/1 ms)) after the step.
  std::map<std::string, double> solution(double t) const {
    double source = t < 1e-3 ? 0.0 : 10.0;
    double vc = t < 1e-3 ? 0.0 : 10.0 * (1.0 - std::exp(-(t - 1e-3) / 1e-3));
    double current = (source - vc) / 1e3;
    std::map<std::string, double> values;
    one_port(values, "V", source, 0.0, -current);  // the source delivers the current
    one_port(values, "R", source, vc, current);
    one_port(values, "C", vc, 0.0, current);
    values["R.R_actual"] = 1e3;
    values["R.LossPower"] = (source - vc) * current;
    values["der(C.v)"] = current / 1e-6;
    values["G.p.v"] = 0.0;
    values["G.p.i"] = 0.0;
    return values;
  }

  Circuit circuit;
  flatten::FlatSystem flat;
};

TEST_F(RCStepCircuit, IsSquare) { EXPECT_EQ(flat.equations.size(), flat.variables.size()); }

TEST_F(RCStepCircuit, HoldsAtTheAnalyticSolution) {
  for (double t : {0.5e-3, 1e-3, 1.7e-3, 4e-3})
    EXPECT_NEAR(max_residual(flat, solution(t), t), 0.0, 1e-9) << "t = " << t;
}

TEST_F(RCStepCircuit, FailsWhenTheCurrentHasTheWrongSign) {
  std::map<std::string, double> values = solution(2e-3);
  double current = values["R.i"];
  one_port(values, "C", values["C.v"], 0.0, -current);
  EXPECT_GT(max_residual(flat, values, 2e-3), current);
}

// A constant current source drives R through an ammeter; a voltmeter reads R.
TEST(SensorCircuit, MetersReadTheResistorsCurrentAndVoltage) {
  Circuit circuit;
  circuit.add("I", "ElectricalMagnetic.Analog.Sources.ConstantCurrent");
  circuit.add("CS", "ElectricalMagnetic.Analog.Sensors.CurrentSensor");
  circuit.add("R", "ElectricalMagnetic.Analog.Basic.Resistor");
  circuit.add("VS", "ElectricalMagnetic.Analog.Sensors.VoltageSensor");
  circuit.add("G", "ElectricalMagnetic.Analog.Basic.Ground");
  circuit.set_parameter("I", "I", 2.0);
  circuit.set_parameter("R", "R", 5.0);
  circuit.connect({"I.n", "CS.p"});
  circuit.connect({"CS.n", "R.p", "VS.p"});
  circuit.connect({"R.n", "I.p", "VS.n", "G.p"});
  flatten::FlatSystem flat = circuit.flatten();
  EXPECT_EQ(flat.equations.size(), flat.variables.size());

  // I pushes 2 A out of its n pin, through CS from p to n, through R from p to n.
  std::map<std::string, double> values;
  one_port(values, "I", 0.0, 10.0, 2.0);
  one_port(values, "R", 10.0, 0.0, 2.0);
  values["R.R_actual"] = 5.0;
  values["R.LossPower"] = 20.0;
  values["CS.p.v"] = values["CS.n.v"] = 10.0;
  values["CS.p.i"] = 2.0;
  values["CS.n.i"] = -2.0;
  values["CS.i"] = 2.0;
  values["VS.p.v"] = 10.0;
  values["VS.n.v"] = 0.0;
  values["VS.p.i"] = values["VS.n.i"] = 0.0;
  values["VS.v"] = 10.0;
  values["G.p.v"] = values["G.p.i"] = 0.0;
  EXPECT_NEAR(max_residual(flat, values, 0.0), 0.0, 1e-12);

  values["VS.v"] = -10.0;  // a voltmeter with its leads swapped is wrong
  EXPECT_DOUBLE_EQ(max_residual(flat, values, 0.0), 20.0);
}

// Signals: Sine drives Gain; the input is bound to the output by connection.
TEST(SignalCircuit, GainScalesTheSine) {
  Circuit circuit;
  circuit.add("s", "Blocks.Sources.Sine");
  circuit.add("g", "Blocks.Math.Gain");
  circuit.set_parameter("g", "k", 2.0);
  circuit.connect({"s.y", "g.u"});
  flatten::FlatSystem flat = circuit.flatten();
  EXPECT_EQ(flat.equations.size(), flat.variables.size());
  double t = 0.1, y = std::sin(2 * std::numbers::pi * t);
  EXPECT_NEAR(max_residual(flat, {{"s.y", y}, {"g.u", y}, {"g.y", 2 * y}}, t), 0.0, 1e-12);
  EXPECT_NEAR(max_residual(flat, {{"s.y", y}, {"g.u", y}, {"g.y", y}}, t), y, 1e-12);
}

}  // namespace
}  // namespace causeway::components::testing
