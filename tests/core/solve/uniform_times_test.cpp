// UniformTimes: t_k = start + k*step from k, the decimal value when start and
// step are decimals, so that sequences meeting at an instant agree on it.
#include "core/solve/uniform_times.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <string>

namespace causeway::solve {
namespace {

// The double a netlist literal "<digits>e<exponent>" reads as.
double literal(long long digits, int exponent) {
  return std::strtod((std::to_string(digits) + "e" + std::to_string(exponent)).c_str(), nullptr);
}

TEST(UniformTimes, InstantsAreTheDecimalTimesNotRoundedProducts) {
  UniformTimes tenths(0, 0.1);
  EXPECT_TRUE(tenths.decimal());
  EXPECT_EQ(tenths.at(3), 0.3);
  EXPECT_NE(3 * 0.1, 0.3);  // what start + k*step in doubles would give
  for (long long k = 0; k <= 100000; ++k) ASSERT_EQ(tenths.at(k), literal(k, -1)) << k;
  UniformTimes micro(0, 20e-6);
  for (long long k = 0; k <= 100000; ++k) ASSERT_EQ(micro.at(k), literal(2 * k, -5)) << k;
  UniformTimes offset(0.05, 0.1);  // 0.05 + k/10 = (5 + 10 k)/100
  for (long long k = 0; k <= 1000; ++k) ASSERT_EQ(offset.at(k), literal(5 + 10 * k, -2)) << k;
  UniformTimes negative(-1, 0.25);
  EXPECT_EQ(negative.at(0), -1.0);
  EXPECT_EQ(negative.at(6), 0.5);
}

TEST(UniformTimes, SequencesThatMeetGiveTheSameDouble) {
  // Output rows every 0.3 s and samples every 0.1 s; rows every 101 us and
  // samples every 100 us (the buck benchmark).
  UniformTimes rows(0, 0.3), samples(0, 0.1);
  for (long long k = 0; k <= 100000; ++k) ASSERT_EQ(rows.at(k), samples.at(3 * k)) << k;
  UniformTimes rows2(0, 101e-6), samples2(0, 1e-4);
  for (long long k = 0; k <= 10000; ++k) ASSERT_EQ(rows2.at(100 * k), samples2.at(101 * k)) << k;
}

TEST(UniformTimes, ComputedStepFallsBackToOneRounding) {
  UniformTimes thirds(0, 1.0 / 3);  // 16 significant digits: a computed value
  EXPECT_FALSE(thirds.decimal());
  EXPECT_EQ(thirds.at(3), 1.0);
  EXPECT_EQ(thirds.at(300), 100.0);
  // A numerator beyond 2^53 units: fma, close to the exact value.
  UniformTimes fine(0, 1e-15);
  const long long k = 1LL << 60;
  EXPECT_NEAR(fine.at(k), static_cast<double>(k) * 1e-15, 1e-15 * static_cast<double>(k) * 1e-15);
}

TEST(UniformTimes, FirstAfterAndContains) {
  UniformTimes tenths(0, 0.1);
  EXPECT_EQ(tenths.first_after(-5), 0);
  EXPECT_EQ(tenths.first_after(0.0), 1);
  EXPECT_EQ(tenths.first_after(0.3), 4);  // 0.3 itself is not after 0.3
  EXPECT_EQ(tenths.first_after(0.29999999999999993), 3);
  EXPECT_EQ(tenths.first_after(1e6), 10000001);
  std::int64_t k = -1;
  EXPECT_TRUE(tenths.contains(0.3, 1e-9, &k));
  EXPECT_EQ(k, 3);
  EXPECT_TRUE(tenths.contains(3 * 0.1, 1e-9));  // within the tolerance
  EXPECT_FALSE(tenths.contains(0.35, 1e-9));
  EXPECT_FALSE(tenths.contains(-0.1, 1e-9));  // before the start
}

}  // namespace
}  // namespace causeway::solve
