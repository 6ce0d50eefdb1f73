// The coarse rolling tire of tests/support/tire_rolling_scene.hpp on 2 ranks: the same
// requirements and stored values as on 1 rank (tests/regression/test_tire_rolling.cpp), within
// the tolerances that cover how far round-off takes a rolling coarse tire.
#include <gtest/gtest.h>

#include "tests/support/record.hpp"
#include "tests/support/tire_rolling_scene.hpp"

TEST(TireRollingRanks, CoarseTireRollsOnTwoRanksAsOnOne) {
  grip::RunOptions o;
  o.write_files = false;
  const grip::RunResult r =
      grip::run_scene(grip::resolve_scene(grip::test::coarse_rolling_tire()), o);
  EXPECT_EQ(r.ranks, 2);
  grip::test::check_coarse_rolling(r);
}
