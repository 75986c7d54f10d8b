#include "core/solve/uniform_times.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace causeway::solve {
namespace {

constexpr std::int64_t kExactIntegers = std::int64_t{1} << 53;
// A value written by hand has at most 15 significant digits (what a double
// keeps of any decimal); one with 16 or 17 was computed (1/3, 2*pi) and is
// better taken as the binary value it is.
constexpr std::int64_t kWrittenMantissa = 1'000'000'000'000'000;  // 10^15
constexpr int kMaxDigits = 22;  // 10^22 is the largest exact power of ten

struct Decimal {
  std::int64_t mantissa = 0;  // x = mantissa * 10^exponent
  int exponent = 0;
};

// The shortest decimal that reads back as x (std::to_chars), as an integer
// mantissa and a power of ten. False for non-finite x.
bool shortest_decimal(double x, Decimal& out) {
  if (!std::isfinite(x)) return false;
  char text[64];
  auto [end, error] = std::to_chars(text, text + sizeof text, x);
  if (error != std::errc()) return false;
  const char* p = text;
  bool negative = *p == '-';
  if (negative) ++p;
  std::int64_t mantissa = 0;
  int exponent = 0;
  bool fraction = false;
  for (; p != end && *p != 'e'; ++p) {
    if (*p == '.') {
      fraction = true;
      continue;
    }
    mantissa = mantissa * 10 + (*p - '0');  // at most 17 digits
    if (fraction) --exponent;
  }
  if (p != end) {  // "e-05", "e+22"
    const char* digits = p + 1;
    if (digits != end && *digits == '+') ++digits;
    int power = 0;
    if (std::from_chars(digits, end, power).ec != std::errc()) return false;
    exponent += power;
  }
  while (mantissa != 0 && mantissa % 10 == 0) {
    mantissa /= 10;
    ++exponent;
  }
  if (mantissa == 0) exponent = 0;
  out = {negative ? -mantissa : mantissa, exponent};
  return true;
}

// mantissa * 10^shift, false if it leaves the exact integers.
bool scaled(std::int64_t mantissa, int shift, std::int64_t& out) {
  for (int k = 0; k < shift; ++k) {
    if (std::abs(mantissa) >= kExactIntegers / 10) return false;
    mantissa *= 10;
  }
  out = mantissa;
  return true;
}

}  // namespace

UniformTimes::UniformTimes(double start, double step) : start_(start), step_(step) {
  Decimal s, d;
  if (!shortest_decimal(start, s) || !shortest_decimal(step, d)) return;
  if (std::abs(s.mantissa) >= kWrittenMantissa || std::abs(d.mantissa) >= kWrittenMantissa) return;
  const int digits = std::max({0, -s.exponent, -d.exponent});
  if (digits > kMaxDigits) return;
  if (!scaled(s.mantissa, digits + s.exponent, start_units_) ||
      !scaled(d.mantissa, digits + d.exponent, step_units_))
    return;
  scale_ = 1;
  for (int k = 0; k < digits; ++k) scale_ *= 10;  // exact up to 10^22
  decimal_ = step_units_ != 0;
}

double UniformTimes::at(std::int64_t k) const {
  if (decimal_) {
    // |start + k*step| < 2^53 in units, without overflow in the test.
    const std::int64_t limit = kExactIntegers - std::abs(start_units_);
    if (k >= 0 && k <= limit / std::abs(step_units_)) {
      return static_cast<double>(start_units_ + k * step_units_) / scale_;
    }
  }
  return std::fma(static_cast<double>(k), step_, start_);
}

std::int64_t UniformTimes::first_after(double t) const {
  if (!(step_ > 0)) return 0;
  double estimate = std::floor((t - start_) / step_);
  if (!(estimate > 0)) estimate = 0;  // also NaN
  std::int64_t k = static_cast<std::int64_t>(estimate);
  while (k > 0 && at(k - 1) > t) --k;  // the estimate may be one too high or low
  while (at(k) <= t) ++k;
  return k;
}

bool UniformTimes::contains(double t, double tolerance, std::int64_t* index) const {
  if (!(step_ > 0)) return false;
  const double estimate = std::round((t - start_) / step_);
  if (!(estimate >= 0)) return false;
  const std::int64_t k = static_cast<std::int64_t>(estimate);
  if (std::abs(at(k) - t) > tolerance * step_) return false;
  if (index) *index = k;
  return true;
}

}  // namespace causeway::solve
