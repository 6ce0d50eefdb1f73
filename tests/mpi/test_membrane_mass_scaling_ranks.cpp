// Mass scaling of the membranes on 2 ranks: the uniform box with cords on its top
// (tests/support/membrane_box_scene.hpp), time.mass_scaling_dt = 4 us, split over the ranks
// (the top nodes on the cut get their row sums and masses from both). Requirement: the added
// mass and the step on 2 ranks equal the 1-rank ones and the closed form to 1e-12 (sums in
// another order: a few ulps), and the 2-rank history equals the 1-rank one to 1e-10 of each
// column's scale (as tests/mpi/test_ranks_match.cpp). Both runs happen inside this 2-rank job:
// the reference with a serial communicator on each process, then the distributed one.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "app/simulation.hpp"
#include "tests/support/membrane_box_scene.hpp"

namespace {

TEST(MembraneMassScalingRanks, TwoRanksAddTheSameMass) {
  const grip::test::MembraneBox b;
  const double target = 4.0e-6;
  const grip::Json scene = grip::resolve_scene(grip::test::membrane_box_scene(b, target));
  grip::RunOptions serial;
  serial.write_files = false;
  serial.serial = true;
  const grip::RunResult one = grip::run_scene(scene, serial);
  grip::RunOptions dist;
  dist.write_files = false;
  const grip::RunResult two = grip::run_scene(scene, dist);
  EXPECT_EQ(one.ranks, 1);
  EXPECT_EQ(two.ranks, 2);
  const double added = b.added_mass(target / b.safety);
  std::printf("  added %.12g kg (1 rank), %.12g kg (2 ranks), closed form %.12g kg\n",
              one.added_mass, two.added_mass, added);
  EXPECT_NEAR(one.added_mass / added, 1.0, 1e-12);
  EXPECT_NEAR(two.added_mass / added, 1.0, 1e-12);
  EXPECT_NEAR(two.dt_initial / target, 1.0, 1e-12);
  EXPECT_NEAR(two.dt_max / target, 1.0, 1e-12);
  EXPECT_EQ(one.steps, two.steps);
  ASSERT_EQ(one.columns, two.columns);
  ASSERT_EQ(one.history.size(), two.history.size());
  // energy_error = |E - E0| / max(KE, IE, |WK|) of its row: compared as the energy it stands
  // for, against the run's largest energy (its first rows are ratios of round-off)
  const int cKE = one.column("kinetic_energy"), cIE = one.column("internal_energy"),
            cW = one.column("external_work");
  auto denom = [&](const std::vector<double>& row) {
    return std::max({row[cKE], row[cIE], std::abs(row[cW])});
  };
  for (size_t c = 0; c < one.columns.size(); ++c) {
    const bool energy_error = one.columns[c] == "energy_error";
    double scale = 0;
    for (const auto& row : one.history)
      scale = std::max(scale, energy_error ? denom(row) : std::abs(row[c]));
    for (size_t r = 0; r < one.history.size(); ++r) {
      const double diff = std::abs(one.history[r][c] - two.history[r][c]) *
                          (energy_error ? denom(one.history[r]) : 1.0);
      EXPECT_LE(diff, 1e-10 * scale + 1e-300) << one.columns[c] << " row " << r << ": "
                                              << one.history[r][c] << " vs " << two.history[r][c];
    }
  }
}

}  // namespace
