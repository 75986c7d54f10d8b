#pragma once
// The instants of a uniform sequence t_k = start + k * step: the rows of the
// output grid and the instants of sample(start, period). Each t_k is computed
// from its integer k alone, never by accumulation.
//
// When start and step are decimal numbers of at most 15 significant digits
// (every value a netlist gives: 0.1, 20e-6, 1e-4, 2.5; 1/f for a round f),
// t_k is the double nearest to the exact
// decimal start + k*step: the numerator in units of the last decimal digit
// is an integer below 2^53, so one division by an exact power of ten rounds
// it correctly. So 3 * 0.1 gives 0.3, not 0.30000000000000004, and two
// sequences that meet at an instant (rows every 0.3 s, samples every 0.1 s,
// or rows every 101 us and samples every 100 us) give it the same double.
// Otherwise (a computed step such as 1/3, or a numerator beyond 2^53) t_k is
// fma(k, step, start), rounded once.
#include <cstdint>

namespace causeway::solve {

class UniformTimes {
 public:
  UniformTimes() = default;
  UniformTimes(double start, double step);

  double at(std::int64_t k) const;
  // The smallest k >= 0 with at(k) > t.
  std::int64_t first_after(double t) const;
  // Whether t is one of the instants, within `tolerance` times the step;
  // k receives its index.
  bool contains(double t, double tolerance, std::int64_t* k = nullptr) const;

  double start() const { return start_; }
  double step() const { return step_; }
  bool decimal() const { return decimal_; }

 private:
  double start_ = 0, step_ = 0;
  bool decimal_ = false;
  std::int64_t start_units_ = 0, step_units_ = 0;  // in units of 10^-digits
  double scale_ = 1;                               // 10^digits, exact
};

}  // namespace causeway::solve
