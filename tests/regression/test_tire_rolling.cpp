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

// Requirement: scene.initial_velocity.point defaults to the tire's centre with generator tire
// (the rim's axis), so that a rolling start written without it spins the tire about its own
// axis: the first history row (t = 0) has the kinetic energy of the scene that gives the point
// [0, 0, 0.317] (equal to round-off) and a rim reaction that is the inflation's, not the
// 1e7 N of a tire spun about its contact line. The origin stays the default of other meshes.
TEST(TireRolling, InitialRotationDefaultsToTheTiresCentre) {
  grip::Json s = grip::test::coarse_rolling_tire();
  s["time"]["end"] = 1e-5;
  grip::RunOptions o;
  o.write_files = false;
  const grip::RunResult given = grip::run_scene(grip::resolve_scene(s), o);
  s["initial_velocity"].erase("point");
  const grip::RunResult deflt = grip::run_scene(grip::resolve_scene(s), o);
  const int ck = given.column("kinetic_energy"), cr = given.column("reaction_rim_x");
  const double ke = given.history.front()[ck];
  EXPECT_GT(ke, 100.0);  // not vacuous: the tire spins (about 2 kJ at 53.5 rad/s)
  EXPECT_NEAR(deflt.history.front()[ck], ke, 1e-12 * ke);
  EXPECT_LT(std::abs(deflt.history.back()[cr]), 1e3);
}
