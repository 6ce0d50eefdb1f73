// Requirement: a coupled thermal run on 2 ranks gives the 1-rank history
// within the CVODE tolerance. Scene: a thin block (8 x 8 x 1 hex8) pressed onto a rotating drum,
// so that the contact pressure, the frictional flux and the surface temperature vary across the
// bottom (293.2 ... 300.7 K) and lateral conduction crosses the partition; mu depends on T
// (wlf_savkoor), so the temperatures also feed back into the mechanics.
//
// The 1-rank reference runs inside the MPI job on a serial communicator with the default
// solver (klu); on 2 ranks the thermal vector is N_Vector_Parallel and the solver spgmr (or
// columns, asked for in the second test). The
// two integrations differ by their CVODE errors, each held per step to about
// rtol |T| + atol = 1e-6 x 300 K = 3e-4 K; for this dissipative (heat) problem the global error
// stays of the order of the local one, so the bound is 5 local tolerances, 1.5e-3 K, on every
// temperature of every history row (measured: 5.4e-4 K). The mechanics is bitwise the same on
// 1 and 2 ranks (tests/mpi/test_ranks_match.cpp); here it sees the slightly different
// temperatures through mu: |dmu/dT| is about 0.03 1/K here (mu falls from 0.28 to 0.16 over
// 4.7 K), so the temperature bound allows 0.03 x 1.5e-3 = 5e-5 in mu; held to 2e-4 absolute
// to leave room for the mechanics' response to it (measured: 5e-5).
#include <gtest/gtest.h>

#include <Tpetra_Core.hpp>
#include <cmath>
#include <string>

#include "app/simulation.hpp"
#include "tests/support/drum_scene.hpp"
#include "tests/support/record.hpp"

namespace {

// The drum on 1 rank (serial communicator, the default klu) and on 2 ranks with the given
// linear solver (klu becomes spgmr there, columns stays): the largest history differences of
// the temperatures and of mu_eff, checked against the bounds above and recorded.
void two_ranks_match_one(const std::string& solver_2ranks, const std::string& expect_2ranks) {
  const grip::Json scene = grip::resolve_scene(grip::test::drum_scene());
  grip::Json scene2 = scene;
  scene2["thermal"]["cvode"]["linear_solver"] = solver_2ranks;
  grip::RunOptions serial;
  serial.write_files = false;
  serial.serial = true;
  const grip::RunResult one = grip::run_scene(scene, serial);
  grip::RunOptions dist;
  dist.write_files = false;
  const grip::RunResult two = grip::run_scene(scene2, dist);
  ASSERT_EQ(two.ranks, 2);
  EXPECT_EQ(one.thermal.at("linear_solver").get<std::string>(), "klu");
  EXPECT_EQ(two.thermal.at("linear_solver").get<std::string>(), expect_2ranks);
  ASSERT_EQ(one.history.size(), two.history.size());
  double worst_T = 0, worst_mu = 0;
  for (const char* col : {"mean_contact_temperature", "max_surface_temperature"}) {
    const int c = one.column(col);
    for (size_t r = 0; r < one.history.size(); ++r)
      worst_T = std::max(worst_T, std::abs(one.history[r][c] - two.history[r][c]));
  }
  const int m = one.column("mu_eff");
  for (size_t r = 0; r < one.history.size(); ++r)
    worst_mu = std::max(worst_mu, std::abs(one.history[r][m] - two.history[r][m]));
  if (Tpetra::getDefaultComm()->getRank() == 0)
    std::printf("1 rank (klu) vs 2 ranks (%s): temperatures %.2e K, mu_eff %.2e\n",
                expect_2ranks.c_str(), worst_T, worst_mu);
  EXPECT_LT(worst_T, 1.5e-3);
  EXPECT_LT(worst_mu, 2e-4);
  const std::string cr =
      "thin block on a rotating drum, wlf_savkoor, 1 rank klu vs 2 ranks " + expect_2ranks;
  grip::test::record(cr, "max temperature difference", worst_T, 1.5e-3)
      .unit("K")
      .note("5 x rtol T");
  grip::test::record(cr, "max mu_eff difference", worst_mu, 2e-4);
  // not vacuous: the surface heats non-uniformly by several kelvin
  EXPECT_GT(
      one.final_value("max_surface_temperature") - one.final_value("mean_contact_temperature"),
      1.0);
  EXPECT_GT(one.final_value("mean_contact_temperature") - 293.15, 3.0);
}

TEST(ThermalRanks, CoupledHistoryEqualsOneRankWithinTheCvodeTolerance) {
  two_ranks_match_one("klu", "spgmr");
}

// `thermal.cvode.linear_solver: columns` keeps its solver on 2 ranks (the column blocks are
// local to a rank): the same bounds against the 1-rank klu run.
TEST(ThermalRanks, ColumnsSolverOnTwoRanksEqualsOneRankKlu) {
  two_ranks_match_one("columns", "columns");
}

}  // namespace
