#pragma once
// Independent reference solutions computed inside the tests, so that the
// end-to-end checks do not depend on the engine under test.
#include <vector>

namespace causeway::e2e {

// Complete elliptic integral of the first kind K(k) = ∫0^{π/2} dθ/sqrt(1 - k² sin²θ),
// by the arithmetic-geometric mean: K(k) = π / (2 AGM(1, sqrt(1 - k²)))
// (Abramowitz & Stegun 17.6).
double elliptic_k(double k);

// Open-ended RC ladder of n equal cells (series R, shunt C to ground) fed by
// a constant voltage v_source, all capacitor voltages 0 at t = 0:
//   RC v_k' = v_{k-1} - 2 v_k + v_{k+1} (k < n),  RC v_n' = v_{n-1} - v_n,  v_0 = v_source.
// Returns the n capacitor voltages at each of `times` (ascending, >= 0),
// integrated by classical RK4 with the fixed step `step`.
std::vector<std::vector<double>> rc_ladder_voltages(int n, double rc, double v_source,
                                                    const std::vector<double>& times, double step);

}  // namespace causeway::e2e
