// Requirement: on 2 ranks, as on 1 (tests/verification/test_frictional_energy_release.cpp),
// the nodes' frictional energies of a block whose sliding edge nodes lift off never decrease,
// sum to frictional_dissipation (1e-12), and the thermal closure holds (1e-9); the dissipation
// equals the 1-rank run's (the mechanics is the same to round-off: 1e-9 relative).
#include <gtest/gtest.h>

#include <Tpetra_Core.hpp>
#include <cmath>

#include "app/simulation.hpp"
#include "tests/support/liftoff_scene.hpp"

TEST(FrictionalEnergyRanks, NodeEnergiesNeverDecreaseOnTwoRanks) {
  const int rank = Tpetra::getDefaultComm()->getRank();
  const grip::Json scene = grip::resolve_scene(grip_test::liftoff_scene());
  const std::string base = std::string(GRIP_BINARY_DIR) + "/test_tmp/frictional_energy_ranks";
  grip::RunOptions serial;
  serial.serial = true;
  serial.output_dir = base + "_serial_" + std::to_string(rank);
  const grip::RunResult one = grip::run_scene(scene, serial);
  grip::RunOptions dist;
  dist.output_dir = base + "_2ranks";
  const grip::RunResult two = grip::run_scene(scene, dist);
  ASSERT_EQ(two.ranks, 2);
  const double D = two.final_value("frictional_dissipation");
  EXPECT_NEAR(D, one.final_value("frictional_dissipation"), 1e-9 * D);
  EXPECT_LT(std::abs(two.thermal.at("closure_error").get<double>()), 1e-9);
  if (rank == 0) {
    const grip_test::LiftoffFrames f =
        grip_test::read_liftoff_frames(dist.output_dir + "/fields.h5");
    ASSERT_EQ(f.frames, 41);
    EXPECT_GE(f.lifted_after_slip, 1);
    EXPECT_LE(f.largest_decrease, 0.0);
    EXPECT_NEAR(f.last_sum, D, 1e-12 * D);
  }
}
