#include "components/Blocks/Continuous/TransferFunction.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "core/common/error.hpp"
#include "core/model/registry.hpp"

namespace causeway::components::blocks {

TransferFunction::TransferFunction() {
  b = &vector_parameter(
      "b", "", {1.0},
      "Numerator coefficients of transfer function (e.g., 2*s+3 is specified as {2,3})");
  a = &vector_parameter(
      "a", "", {1.0},
      "Denominator coefficients of transfer function (e.g., 5*s+6 is specified as {5,6})");
  declare_init_type(Init::NoInit);
  x_start =
      &vector_parameter("x_start", "", {}, "Initial or guess values of states (default: zeros)");
  y_start =
      parameter("y_start", "", 0.0,
                "Initial value of output (derivatives of y are zero up to nx-1-th derivative)");
}

void TransferFunction::configure(const model::ParameterEvaluator& value) {
  InitializedBlock::configure(value);
  const std::size_t na = a->size(), nb = b->size();
  auto at = [&](const model::ArrayParameter* array) {
    return array->where.known() ? array->where : where();
  };
  if (na == 0)
    throw ModelError("a is empty: the denominator needs at least one coefficient", at(a), path());
  if (nb == 0)
    throw ModelError("b is empty: the numerator needs at least one coefficient", at(b), path());
  if (nb > na)
    throw ModelError("Transfer function is not proper: b has " + std::to_string(nb) +
                         " coefficients, a only " + std::to_string(na),
                     at(b), path());
  if (value((*a)[0]) == 0.0)
    throw ModelError("a[1] = 0: the leading denominator coefficient must not be zero", at(a),
                     path());
  const std::size_t nx = na - 1;
  if (x_start->size() != 0 && x_start->size() != nx)
    throw ModelError("x_start has " + std::to_string(x_start->size()) +
                         " elements; the transfer function has " + std::to_string(nx) + " states",
                     at(x_start), path());
  if (init() == Init::InitialOutput && nx == 0)
    throw ModelError("initType = InitialOutput needs a state; with nx = 0 the output is y = d*u",
                     where(), path());
  // MSL: a_end = if a[end] > 100*eps*sqrt(a*a) then a[end] else 1.0
  double norm = 0.0;
  for (std::size_t j = 0; j < na; ++j) norm += value((*a)[j]) * value((*a)[j]);
  a_end_ = value((*a)[na - 1]) > 100.0 * std::numeric_limits<double>::epsilon() * std::sqrt(norm)
               ? (*a)[na - 1]
               : model::Expr(1.0);
  for (std::size_t i = 1; i <= nx; ++i) {
    const model::Expr start = x_start->size() == 0 ? model::Expr(0.0) : (*x_start)[i - 1];
    model::Variable& state =
        add_variable("x[" + std::to_string(i) + "]", "",
                     {.description = "State of transfer function from controller canonical form"});
    state.start = start;
    x_.push_back(state.expr());
    model::Variable& scaled =
        add_variable("x_scaled[" + std::to_string(i) + "]", "", {.description = "Scaled vector x"});
    scaled.start = start * a_end_;
    x_scaled_.push_back(scaled.expr());
  }
}

void TransferFunction::equations(model::Equations& eq) const {
  using symbolic::Expr;
  const std::size_t na = a->size(), nb = b->size(), nx = x_scaled_.size();
  if (nx + 1 != na)
    internal_error("TransferFunction: states not declared for a (configure() not run)");
  // bb = {zeros(na - nb), b}, indexed 0..na-1 as a.
  auto bb = [&](std::size_t j) { return j < na - nb ? Expr(0.0) : (*b)[j - (na - nb)]; };
  const Expr d = bb(0) / (*a)[0];
  if (nx == 0) {
    eq.add(y == d * u);
    return;
  }
  Expr feedback = 0.0, output = 0.0;
  for (std::size_t j = 1; j < na; ++j) {
    feedback = feedback + (*a)[j] * x_scaled_[j - 1];
    output = output + (bb(j) - d * (*a)[j]) * x_scaled_[j - 1];
  }
  eq.add(der(x_scaled_[0]) == (-feedback + a_end_ * u) / (*a)[0]);
  for (std::size_t i = 1; i < nx; ++i) eq.add(der(x_scaled_[i]) == x_scaled_[i - 1]);
  eq.add(y == output / a_end_ + d * u);
  for (std::size_t i = 0; i < nx; ++i) eq.add(x_[i] == x_scaled_[i] / a_end_);
  switch (init()) {
    case Init::NoInit:
      break;
    case Init::SteadyState:
      for (const Expr& x : x_scaled_) add_steady_state(eq, {x});
      break;
    case Init::InitialState:
      for (std::size_t i = 0; i < nx; ++i)
        add_initial_values(
            eq, {{x_scaled_[i], (x_start->size() == 0 ? Expr(0.0) : (*x_start)[i]) * a_end_}});
      break;
    case Init::InitialOutput:
      add_initial_values(eq, {{y, y_start}});
      for (std::size_t i = 1; i < nx; ++i) add_steady_state(eq, {x_scaled_[i]});
      break;
  }
}

CAUSEWAY_COMPONENT(
    TransferFunction, "Blocks.Continuous.TransferFunction",
    "Linear transfer function b(s)/a(s) in controller canonical form (scaled states)");

}  // namespace causeway::components::blocks
