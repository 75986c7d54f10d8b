#include "tests/e2e/reference_solutions.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace causeway::e2e {

double elliptic_k(double k) {
  double a = 1.0, b = std::sqrt(1.0 - k * k);
  while (std::abs(a - b) > 1e-16 * a) {
    double mean = 0.5 * (a + b);
    b = std::sqrt(a * b);
    a = mean;
  }
  return std::numbers::pi / (2.0 * a);
}

namespace {

std::vector<double> ladder_derivative(const std::vector<double>& v, double rc, double v_source) {
  const size_t n = v.size();
  std::vector<double> dv(n);
  for (size_t k = 0; k < n; ++k) {
    double left = k == 0 ? v_source : v[k - 1];
    double current_in = left - v[k];
    double current_out = k + 1 < n ? v[k] - v[k + 1] : 0.0;
    dv[k] = (current_in - current_out) / rc;
  }
  return dv;
}

}  // namespace

std::vector<std::vector<double>> rc_ladder_voltages(int n, double rc, double v_source,
                                                    const std::vector<double>& times, double step) {
  std::vector<double> v(n, 0.0), stage(n);
  std::vector<std::vector<double>> samples;
  double t = 0.0;
  for (double target : times) {
    while (t < target - 1e-15) {
      double h = std::min(step, target - t);
      auto k1 = ladder_derivative(v, rc, v_source);
      for (int i = 0; i < n; ++i) stage[i] = v[i] + 0.5 * h * k1[i];
      auto k2 = ladder_derivative(stage, rc, v_source);
      for (int i = 0; i < n; ++i) stage[i] = v[i] + 0.5 * h * k2[i];
      auto k3 = ladder_derivative(stage, rc, v_source);
      for (int i = 0; i < n; ++i) stage[i] = v[i] + h * k3[i];
      auto k4 = ladder_derivative(stage, rc, v_source);
      for (int i = 0; i < n; ++i) v[i] += h / 6.0 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
      t += h;
    }
    samples.push_back(v);
  }
  return samples;
}

}  // namespace causeway::e2e
