#pragma once
// Material.SoftMagnetic.mu_rApprox (MSL 4.0 Magnetic.FluxTubes.Material.
// SoftMagnetic.mu_rApprox): relative permeability of a soft magnetic material
// as a function of the flux density B, after [Ro00] (Roschke, Elektromagnetische
// Antriebe, 2000):
//   B_N  = |B/B_myMax|
//   mu_r = 1 + (mu_i - 1 + c_a*B_N)/(1 + c_b*B_N + B_N^n)
// The five coefficients are the fields of a Material.SoftMagnetic record
// (mu_i, B_myMax, c_a, c_b, n; see ElectricSheet.cpp).
#include "core/symbolic/expr.hpp"

namespace causeway::components::material {

// The normalized flux density B_N = |B/B_myMax|.
inline symbolic::Expr normalized_flux_density(const symbolic::Expr& B,
                                              const symbolic::Expr& B_myMax) {
  return abs(B / B_myMax);
}

// mu_r from the normalized flux density B_N and the material coefficients.
inline symbolic::Expr mu_rApprox_of_normalized(const symbolic::Expr& B_N,
                                               const symbolic::Expr& mu_i,
                                               const symbolic::Expr& c_a, const symbolic::Expr& c_b,
                                               const symbolic::Expr& n) {
  return 1.0 + (mu_i - 1.0 + c_a * B_N) / (1.0 + c_b * B_N + pow(B_N, n));
}

// mu_r(B) for the material (mu_i, B_myMax, c_a, c_b, n).
inline symbolic::Expr mu_rApprox(const symbolic::Expr& B, const symbolic::Expr& mu_i,
                                 const symbolic::Expr& B_myMax, const symbolic::Expr& c_a,
                                 const symbolic::Expr& c_b, const symbolic::Expr& n) {
  return mu_rApprox_of_normalized(normalized_flux_density(B, B_myMax), mu_i, c_a, c_b, n);
}

}  // namespace causeway::components::material
