#pragma once
// ElectricalMagnetic.Analog.Basic.M_Transformer: generic transformer with a
// free number of inductors (MSL 4.0).
//   connectors  p[1..N] (PositivePin), n[1..N] (NegativePin): one pair per inductor
//   parameters  N = 3                          number of inductors (structural, >= 1)
//               L [H] = {1, 0.1, 0.2, 2, 0.3, 3}   the upper triangle of the inductance
//                                              matrix row by row, N*(N + 1)/2 values:
//                                              L1, M12, .., M1N, L2, M23, .., LN
//   variables   v[j] [V]  voltage drop over inductor j
//               i[j] [A]  current through inductor j (start 0, fixed)
//   equations   v[j] = p[j].v - n[j].v;  0 = p[j].i + n[j].i;  i[j] = p[j].i
//               v = Lm*der(i), Lm the symmetric matrix:
//               Lm[s,z] = Lm[z,s] = L[(s - 1)*N - div((s - 1)*s, 2) + z] for z >= s
// MSL computes Lm as a parameter matrix in an initial equation; here its
// entries are the elements of L themselves. N = 2 with L = {L1, M, L2} is
// Transformer.
#include <vector>

#include "core/model/component.hpp"
#include "domains/electrical/Pin.hpp"

namespace causeway::components::electrical {

class M_Transformer : public model::Component {
 public:
  M_Transformer();
  void configure(const model::ParameterEvaluator& value) override;
  void equations(model::Equations& eq) const override;

 private:
  // Lm[s][z], 0-based, from the upper triangle in L.
  const model::Expr& Lm(std::size_t s, std::size_t z) const;

  model::Expr N;
  const model::ArrayParameter& L;
  std::size_t count_ = 0;
  std::vector<domains::electrical::PositivePin*> p_;
  std::vector<domains::electrical::NegativePin*> n_;
  std::vector<model::Expr> v_, i_;
};

}  // namespace causeway::components::electrical
