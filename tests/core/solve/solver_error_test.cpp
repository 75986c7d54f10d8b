#include "core/solve/solver_error.hpp"

#include <gtest/gtest.h>

namespace causeway::solve {
namespace {

TEST(SolverError, MessageNamesTimeReasonAndSuspects) {
  SolverError error(1.234e-3, "IDASolve failed: IDA_CONV_FAIL (-4)", {"a", "b", "c"});
  EXPECT_STREQ(error.what(),
               "solver failed at t = 0.001234 s: IDASolve failed: IDA_CONV_FAIL (-4); "
               "largest errors in: a, b, c");
  EXPECT_DOUBLE_EQ(error.time, 1.234e-3);
  EXPECT_EQ(error.suspects.size(), 3u);
}

TEST(SolverError, MessageWithoutSuspectsHasNoSuspectList) {
  SolverError error(0.5, "klu failed");
  EXPECT_STREQ(error.what(), "solver failed at t = 0.5 s: klu failed");
}

}  // namespace
}  // namespace causeway::solve
