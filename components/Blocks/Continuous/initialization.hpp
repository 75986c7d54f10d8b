#pragma once
// Modelica.Blocks.Types.Init for the Blocks.Continuous blocks: the parameter
// initType with MSL's literals and each block's MSL default, its value read
// in configure() (a structural choice, MSL's annotation(Evaluate = true)),
// and the initial equations it selects, which equations() adds through
// Equations::add_initial:
//   NoInit         no initial equations: start values are guesses (the engine
//                  starts a state left without a condition from its start value, with a note)
//   SteadyState    der(x) = 0 for the block's states
//   InitialState   x = x_start for the block's states
//   InitialOutput  y = y_start (and, as each block says, steady state of the others)
#include <initializer_list>
#include <string>
#include <utility>

#include "core/common/error.hpp"
#include "core/model/component.hpp"

namespace causeway::components::blocks {

// Numbered as the enumeration's literals (1-based, as enumeration_parameter stores them).
enum class Init { NoInit = 1, SteadyState = 2, InitialState = 3, InitialOutput = 4 };

inline const char* to_literal(Init init) {
  switch (init) {
    case Init::NoInit:
      return "NoInit";
    case Init::SteadyState:
      return "SteadyState";
    case Init::InitialState:
      return "InitialState";
    case Init::InitialOutput:
      return "InitialOutput";
  }
  return "NoInit";
}

// A block (`Base`: SISO, or Component for blocks with other connectors) with
// the parameter initType. The constructor calls declare_init_type() with
// MSL's default; a block that overrides configure() calls this one first.
// Until configure() runs, init() is that default.
template <class Base>
class InitializedBlock : public Base {
 public:
  void configure(const model::ParameterEvaluator& value) override {
    const double number = value(initType_);
    if (!(number >= 1 && number <= 4))
      throw ModelError("initType = " + std::to_string(number) +
                           " is not a Modelica.Blocks.Types.Init (NoInit, SteadyState, "
                           "InitialState, InitialOutput)",
                       this->where(), this->path());
    init_ = static_cast<Init>(static_cast<int>(number));
  }

 protected:
  void declare_init_type(Init default_value) {
    initType_ = this->enumeration_parameter(
        "initType", {"NoInit", "SteadyState", "InitialState", "InitialOutput"},
        to_literal(default_value), "Type of initialization");
    init_ = default_value;
  }
  Init init() const { return init_; }

 private:
  model::Expr initType_;
  Init init_ = Init::NoInit;
};

// The initType MSL's PID and LimPID give their inner Integrator I and
// Derivative D for the controller's initType (MSL 4.0 PID documentation).
inline Init integrator_init(Init controller) {
  if (controller == Init::SteadyState || controller == Init::InitialState) return controller;
  return Init::NoInit;
}
inline Init derivative_init(Init controller) {
  if (controller == Init::SteadyState || controller == Init::InitialOutput)
    return Init::SteadyState;
  if (controller == Init::InitialState) return Init::InitialState;
  return Init::NoInit;
}

// der(x) = 0 for each state x (SteadyState).
inline void add_steady_state(model::Equations& eq, std::initializer_list<model::Expr> states) {
  for (const model::Expr& x : states) eq.add_initial(der(x) == 0.0);
}

// variable = value for each pair (InitialState: x = x_start; InitialOutput: y = y_start).
inline void add_initial_values(model::Equations& eq,
                               std::initializer_list<std::pair<model::Expr, model::Expr>> values) {
  for (const auto& [variable, value] : values) eq.add_initial(variable == value);
}

}  // namespace causeway::components::blocks
