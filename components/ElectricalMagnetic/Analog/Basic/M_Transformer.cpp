#include "components/ElectricalMagnetic/Analog/Basic/M_Transformer.hpp"

#include <string>
#include <utility>

#include "core/common/error.hpp"
#include "core/model/registry.hpp"

namespace causeway::components::electrical {

M_Transformer::M_Transformer()
    : N(integer_parameter("N", 3, "Number of inductors")),
      L(vector_parameter("L", "H", {1, 0.1, 0.2, 2, 0.3, 3},
                         "Inductances and coupling inductances")) {}

void M_Transformer::configure(const model::ParameterEvaluator& value) {
  const double inductors = value(N);
  if (!(inductors >= 1) || inductors != static_cast<double>(static_cast<long>(inductors)))
    throw ModelError("N = " + std::to_string(inductors) + " must be an integer >= 1", where(),
                     path());
  count_ = static_cast<std::size_t>(inductors);
  const std::size_t dimL = count_ * (count_ + 1) / 2;
  if (L.size() != dimL)
    throw ModelError(
        "L has " + std::to_string(L.size()) + " values; N = " + std::to_string(count_) +
            " needs N*(N + 1)/2 = " + std::to_string(dimL) + " (L1, M12, .., M1N, L2, .., LN)",
        where(), path());
  for (std::size_t j = 1; j <= count_; ++j) {
    const std::string index = "[" + std::to_string(j) + "]";
    p_.push_back(&connector<domains::electrical::PositivePin>("p" + index));
    n_.push_back(&connector<domains::electrical::NegativePin>("n" + index));
    v_.push_back(
        add_variable("v" + index, "V", {.description = "Voltage drop over inductors"}).expr());
    i_.push_back(
        add_variable("i" + index, "A",
                     {.start = 0.0, .fixed = true, .description = "Current through inductors"})
            .expr());
  }
}

const model::Expr& M_Transformer::Lm(std::size_t s, std::size_t z) const {
  if (z < s) std::swap(s, z);
  // MSL's L[(s - 1)*N - div((s - 1)*s, 2) + z] with 1-based s, z.
  return L[s * count_ - s * (s + 1) / 2 + z];
}

void M_Transformer::equations(model::Equations& eq) const {
  for (std::size_t j = 0; j < count_; ++j) {
    eq.add(v_[j] == p_[j]->v - n_[j]->v);
    eq.add(0.0 == p_[j]->i + n_[j]->i);
    eq.add(i_[j] == p_[j]->i);
    model::Expr flux_change = Lm(j, 0) * der(i_[0]);
    for (std::size_t k = 1; k < count_; ++k) flux_change = flux_change + Lm(j, k) * der(i_[k]);
    eq.add(v_[j] == flux_change);
  }
}

CAUSEWAY_COMPONENT(M_Transformer, "ElectricalMagnetic.Analog.Basic.M_Transformer",
                   "Generic transformer with N coupled inductors: v = Lm*der(i), Lm from the "
                   "upper triangle L");

}  // namespace causeway::components::electrical
