// Requirement: a checkpoint written on one number of ranks restarts on another. Inside this
// 2-rank job: the PCAM paper's sliding block (rigid plate, PCAM contact with friction) runs
// uninterrupted on 1 rank (serial communicator, each process its own directory) with
// checkpoints every 2 ms; the 2-rank run restarts from rank 0's checkpoint at 4 ms. Its history
// rows after the checkpoint equal the uninterrupted ones to 1e-10 of each column's largest
// value (round-off: the sums over ranks are taken in another order). The other way round
// (2 ranks -> 1) as well.
#include <gtest/gtest.h>

#include <Tpetra_Core.hpp>
#include <algorithm>
#include <cmath>
#include <filesystem>

#include "app/simulation.hpp"

namespace fs = std::filesystem;

namespace {

grip::Json scene() {
  grip::Json s =
      grip::read_scene_file(std::string(GRIP_SOURCE_DIR) + "/inputs/paper/block_sliding.yaml");
  s["time"]["end"] = 0.006;
  s["output"]["checkpoint_interval"] = 0.002;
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
