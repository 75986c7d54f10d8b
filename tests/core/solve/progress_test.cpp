#include "core/solve/progress.hpp"

#include <gtest/gtest.h>

#include <cstdio>

namespace causeway::solve {
namespace {

TEST(Progress, LineShowsPercentTimesStepsAndElapsed) {
  EXPECT_EQ(progress_line(4.5e-3, 0, 1e-2, 1234, 2.1),
            "simulating: 45% (t = 4.5e-03 of 1.0e-02 s), 1234 steps, 2.1 s elapsed");
  EXPECT_EQ(progress_line(2.0, 1.0, 2.0, 7, 0.04),
            "simulating: 100% (t = 2.0e+00 of 2.0e+00 s), 7 steps, 0.0 s elapsed");
}

TEST(Progress, ShortRunPrintsNothing) {
  std::FILE* stream = std::tmpfile();
  ASSERT_NE(stream, nullptr);
  {
    Progress progress(0, 1, true, stream);
    for (int k = 0; k <= 10; ++k) progress.update(0.1 * k, 10 * k);
    progress.finish();
  }
  EXPECT_EQ(std::ftell(stream), 0);
  std::fclose(stream);
}

}  // namespace
}  // namespace causeway::solve
