// Requirement: a node's frictional energy (the wear input, field `frictional_energy`) never
// decreases, the nodes sum to `frictional_dissipation`, and the heat that enters the body is
// beta times that energy, also where nodes that slid lift off the road. The scene
// (tests/support/liftoff_scene.hpp): a block tilted by the friction, whose edge nodes slide
// and then open. The elastic-stick account of such a node can be negative (its stick spring
// stiffened with N while it stuck); released as dissipation it lowered the node's energy by up
// to 3.9e-6 J (14 % of it) between two frames and made the thermal model's closure -3.1e-5
// (negative heat is not given to the body). Tolerances: the energies are sums of non-negative
// increments, so no decrease at all; the sum over the nodes and the closure are round-off of a
// few thousand additions (measured 1e-16 and 1.7e-12), held to 1e-12 and 1e-9.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "app/simulation.hpp"
#include "tests/support/liftoff_scene.hpp"
#include "tests/support/record.hpp"

TEST(FrictionalEnergyRelease, NodeEnergiesNeverDecreaseAndTheHeatBalanceCloses) {
  grip::RunOptions o;
  o.output_dir = std::string(GRIP_BINARY_DIR) + "/test_tmp/frictional_energy_release";
  const grip::RunResult r = grip::run_scene(grip::resolve_scene(grip_test::liftoff_scene()), o);
  const grip_test::LiftoffFrames f = grip_test::read_liftoff_frames(o.output_dir + "/fields.h5");
  const double D = r.final_value("frictional_dissipation");
  const double closure = r.thermal.at("closure_error").get<double>();
  std::printf(
      "%d frames, %d nodes lifted off after sliding; largest decrease of a node's "
      "energy %.3e J; sum of the nodes %.9e J, frictional_dissipation %.9e J; thermal "
      "closure %.2e\n",
      f.frames, f.lifted_after_slip, f.largest_decrease, f.last_sum, D, closure);
  ASSERT_EQ(f.frames, 41);
  EXPECT_GE(f.lifted_after_slip, 1);  // not vacuous: sliding nodes do open
  EXPECT_GT(D, 0.01);
  EXPECT_LE(f.largest_decrease, 0.0);
  EXPECT_NEAR(f.last_sum, D, 1e-12 * D);
  EXPECT_LT(std::abs(closure), 1e-9);
  const char* c = "frictional energy of nodes that slide and lift off (block tilted by friction)";
  grip::test::record(c, "largest decrease of a node's frictional energy (J)", f.largest_decrease,
                     0.0);
  grip::test::record(c, "thermal closure (dissipation - stored - road - losses) / dissipation",
                     std::abs(closure), 1e-9);
}
