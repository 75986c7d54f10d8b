#pragma once
// An independent evaluation of MSL 4.0 Material.SoftMagnetic.mu_rApprox and of
// Modelica.Constants.mu_0 for the magnetic tests, written from the MSL source
// rather than shared with the component code it checks.
#include <cmath>
#include <numbers>

namespace causeway::components::testing {

inline constexpr double kMu0 = 4e-7 * std::numbers::pi * 1.00000000055;  // MSL 4.0, CODATA 2018

struct SoftMagneticMaterial {
  double mu_i, B_myMax, c_a, c_b, n;
};

// Material.SoftMagnetic.ElectricSheet.M350_50A of MSL 4.0.
inline constexpr SoftMagneticMaterial kM350_50A{1210, 1.16, 24630, 2.44, 14};

inline double reference_mu_r(double B, const SoftMagneticMaterial& m) {
  const double normalized = std::fabs(B) / m.B_myMax;
  return 1.0 + (m.mu_i - 1.0 + m.c_a * normalized) /
                   (1.0 + m.c_b * normalized + std::pow(normalized, m.n));
}

}  // namespace causeway::components::testing
