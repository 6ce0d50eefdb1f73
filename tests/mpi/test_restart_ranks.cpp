// Requirement: a checkpoint written on one number of ranks restarts on another. Inside this
// 2-rank job: the PCAM paper's sliding block (rigid plate, PCAM contact with friction) runs
// uninterrupted on 1 rank (serial communicator, each process its own directory) with
// checkpoints every 2 ms; the 2-rank run restarts from rank 0's checkpoint at 4 ms. Its history
// rows after the checkpoint equal the uninterrupted ones to 1e-10 of each column's largest
// value (round-off: the sums over ranks are taken in another order). The other way round
// (2 ranks -> 1) as well.
//
// With the thermal model (the thin block on a rotating drum of tests/support/drum_scene.hpp:
// wlf_savkoor friction heated by itself, conduction across the partition) the checkpoint holds
// the thermal unknowns per global node. The restarted run's mu_eff in the first row after the
// checkpoint (computed from the temperatures of the checkpoint) equals the uninterrupted run's
// to 1e-12; the temperatures of that row come after one coupling interval integrated by
// another linear solver (klu on 1 rank, spgmr on 2), so they may differ by one local CVODE
// tolerance, rtol |T| + atol = 3e-4 K; later rows by what separates uninterrupted runs on 1 and
// 2 ranks (1.5e-3 K and 2e-4 in mu_eff, justified in test_thermal_coupled_ranks.cpp).
// Measured: 1.6e-8 K in the first row, 3.4e-8 K and 2.5e-10 in mu_eff over all rows (the
// uninterrupted 1- and 2-rank runs differ by 4e-4 K): the state crosses over whole.
#include <gtest/gtest.h>

#include <Tpetra_Core.hpp>
#include <algorithm>
#include <cmath>
#include <filesystem>

#include "app/simulation.hpp"
#include "input/json_tree.hpp"
#include "tests/support/drum_scene.hpp"

namespace fs = std::filesystem;

namespace {

grip::Json scene() {
  grip::Json s =
      grip::read_scene_file(std::string(GRIP_SOURCE_DIR) + "/inputs/paper/block_sliding.yaml");
  s["time"]["end"] = 0.006;
  s["output"]["checkpoint_interval"] = 0.002;
  s["output"]["checkpoint_at_end"] = false;  // restart from the interval checkpoint
  s["output"]["history_interval"] = 1e-4;
  return grip::resolve_scene(s);
}

// rows of `re` (which start at the checkpoint) against the same times of `full`
double worst_difference(const grip::RunResult& full, const grip::RunResult& re) {
  EXPECT_EQ(full.columns, re.columns);
  EXPECT_FALSE(re.history.empty());
  double worst = 0;
  const size_t offset = full.history.size() - re.history.size();
  for (size_t c = 0; c < full.columns.size(); ++c) {
    if (full.columns[c] == "energy_error") continue;  // a ratio of round-off early on
    // a vector's components share one scale (a component zero by symmetry has no digits)
    auto group = [](const std::string& n) {
      const bool vec = n.rfind("reaction_", 0) == 0 || n.rfind("displacement_", 0) == 0 ||
                       n.rfind("friction_force_", 0) == 0;
      return vec ? n.substr(0, n.size() - 1) : n;
    };
    double scale = 0;
    for (size_t k = 0; k < full.columns.size(); ++k)
      if (group(full.columns[k]) == group(full.columns[c]))
        for (const auto& row : full.history) scale = std::max(scale, std::abs(row[k]));
    if (scale == 0) continue;
    for (size_t r = 0; r < re.history.size(); ++r) {
      const double d = std::abs(full.history[offset + r][c] - re.history[r][c]) / scale;
      EXPECT_LE(d, 1e-10) << full.columns[c] << " row " << offset + r;
      worst = std::max(worst, d);
    }
  }
  return worst;
}

}  // namespace

TEST(RestartRanks, OneRankCheckpointContinuesOnTwo) {
  const int rank = Tpetra::getDefaultComm()->getRank();
  const fs::path base = fs::path(GRIP_BINARY_DIR) / "test_tmp" / "restart_ranks";
  const fs::path mine = base / ("serial_" + std::to_string(rank));
  fs::remove_all(mine);
  grip::RunOptions serial;
  serial.serial = true;
  serial.output_dir = mine.string();
  const grip::RunResult full = grip::run_scene(scene(), serial);
  Tpetra::getDefaultComm()->barrier();
  grip::RunOptions two;
  two.output_dir = (base / "two").string();
  two.restart_dir = (base / "serial_0").string();
  const grip::RunResult re = grip::run_scene(scene(), two);
  EXPECT_EQ(re.ranks, 2);
  EXPECT_EQ(re.steps, full.steps);
  const double w = worst_difference(full, re);
  if (rank == 0) std::printf("1 -> 2 ranks: worst difference / column scale %.3e\n", w);
  // and back: an uninterrupted 2-rank run's checkpoint (at 4 ms) restarted on 1 rank
  grip::RunOptions two_full;
  two_full.output_dir = (base / "two_full").string();
  grip::run_scene(scene(), two_full);
  Tpetra::getDefaultComm()->barrier();
  grip::RunOptions one;
  one.serial = true;
  one.write_files = false;
  one.restart_dir = (base / "two_full").string();
  const grip::RunResult back = grip::run_scene(scene(), one);
  const double w2 = worst_difference(full, back);
  if (rank == 0) std::printf("2 -> 1 rank: worst difference / column scale %.3e\n", w2);
}

namespace {

grip::Json drum_scene() {
  grip::Json s = grip::test::drum_scene();
  s["time"]["end"] = 0.008;
  s["output"]["checkpoint_interval"] = 0.005;
  s["output"]["checkpoint_at_end"] = false;  // restart from the interval checkpoint
  return grip::resolve_scene(s);
}

// largest difference of the named columns of `re` against the same times of `full`:
// in the first row after the checkpoint and over all rows
std::pair<double, double> thermal_difference(const grip::RunResult& full, const grip::RunResult& re,
                                             std::initializer_list<const char*> cols) {
  EXPECT_FALSE(re.history.empty());
  const size_t offset = full.history.size() - re.history.size();
  double first = 0, all = 0;
  for (const char* name : cols) {
    const int c = full.column(name);
    for (size_t r = 0; r < re.history.size(); ++r) {
      const double d = std::abs(full.history[offset + r][c] - re.history[r][c]);
      if (r == 0) first = std::max(first, d);
      all = std::max(all, d);
    }
  }
  return {first, all};
}

}  // namespace

TEST(RestartRanks, ThermalCheckpointContinuesOnAnotherNumberOfRanks) {
  const int rank = Tpetra::getDefaultComm()->getRank();
  const fs::path base = fs::path(GRIP_BINARY_DIR) / "test_tmp" / "restart_ranks_thermal";
  const fs::path mine = base / ("serial_" + std::to_string(rank));
  fs::remove_all(mine);
  grip::RunOptions serial;
  serial.serial = true;
  serial.output_dir = mine.string();
  const grip::RunResult one = grip::run_scene(drum_scene(), serial);
  grip::RunOptions two_full;
  two_full.output_dir = (base / "two_full").string();
  const grip::RunResult two = grip::run_scene(drum_scene(), two_full);
  Tpetra::getDefaultComm()->barrier();
  const auto T = {"mean_contact_temperature", "max_surface_temperature"};
  // 1 -> 2 ranks, against the uninterrupted 1-rank run
  grip::RunOptions re2;
  re2.write_files = false;
  re2.restart_dir = (base / "serial_0").string();
  const grip::RunResult up = grip::run_scene(drum_scene(), re2);
  EXPECT_EQ(up.ranks, 2);
  ASSERT_EQ(up.history.size(), 31u);  // rows 5.0 ... 8.0 ms
  const auto [up_first, up_all] = thermal_difference(one, up, T);
  const auto [up_mu0, up_mu] = thermal_difference(one, up, {"mu_eff"});
  // 2 -> 1 rank, against the uninterrupted 2-rank run
  grip::RunOptions re1;
  re1.serial = true;
  re1.write_files = false;
  re1.restart_dir = (base / "two_full").string();
  const grip::RunResult down = grip::run_scene(drum_scene(), re1);
  const auto [down_first, down_all] = thermal_difference(two, down, T);
  const auto [down_mu0, down_mu] = thermal_difference(two, down, {"mu_eff"});
  if (rank == 0)
    std::printf(
        "thermal restart 1 -> 2 ranks: first row %.2e K, all rows %.2e K, mu_eff %.2e\n"
        "thermal restart 2 -> 1 rank:  first row %.2e K, all rows %.2e K, mu_eff %.2e\n",
        up_first, up_all, up_mu, down_first, down_all, down_mu);
  EXPECT_LT(up_first, 3e-4);
  EXPECT_LT(down_first, 3e-4);
  EXPECT_LT(up_mu0, 1e-12);
  EXPECT_LT(down_mu0, 1e-12);
  EXPECT_LT(up_all, 1.5e-3);
  EXPECT_LT(down_all, 1.5e-3);
  EXPECT_LT(up_mu, 2e-4);
  EXPECT_LT(down_mu, 2e-4);
  // the energy bookkeeping continues: the closure of the thermal model holds after the restart
  EXPECT_LT(std::abs(up.thermal.at("closure_error").get<double>()), 1e-4);
  EXPECT_LT(std::abs(down.thermal.at("closure_error").get<double>()), 1e-4);
  // not vacuous: the surface heats by kelvins
  EXPECT_GT(one.final_value("mean_contact_temperature") - 293.15, 2.0);
}
