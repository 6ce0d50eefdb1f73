// A coarse tire rolling at 60 km/h: inflated, loaded by 3871 N at its free-spinning rim, rolled
// for 40 ms (tests/support/tire_rolling_scene.hpp has the scene, the requirements and the
// stored values with their tolerances). On 2 ranks: tests/mpi/test_tire_rolling_ranks.cpp.
#include <gtest/gtest.h>

#include "tests/support/record.hpp"
#include "tests/support/tire_rolling_scene.hpp"

TEST(TireRolling, CoarseTireRollsWithItsPhysics) {
  grip::RunOptions o;
  o.write_files = false;
  const grip::RunResult r =
      grip::run_scene(grip::resolve_scene(grip::test::coarse_rolling_tire()), o);
  grip::test::check_coarse_rolling(r);
  grip::test::record("coarse rolling tire, 40 ms", "max energy error", r.max_energy_error, 1e-3);
}
