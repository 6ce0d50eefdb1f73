// Viscoelastic runs across ranks and restarts. Inside this 2-rank job: the sheared block of
// inputs/examples/viscoelastic_block.yaml (5-term tread series, 4 x 4 x 4 reduced hex8, 20 ms)
// and the same block with F-bar elements (8 points of state per element) run on 1 rank
// (serial communicator) and on 2: every history column agrees to 1e-10 of the column's
// largest value (the sums over ranks are taken in another order: round-off). Then the
// checkpoint at 10 ms of the 1-rank run restarts on 2 ranks and that of the 2-rank run on 1:
// the rows after the checkpoint agree with the uninterrupted run to the same 1e-10 (the
// branches' state travels per global element).
#include <gtest/gtest.h>

#include <Tpetra_Core.hpp>
#include <algorithm>
#include <cmath>
#include <filesystem>

#include "app/simulation.hpp"
#include "input/json_tree.hpp"

namespace fs = std::filesystem;

namespace {

grip::Json scene(const std::string& formulation) {
  grip::Json s = grip::read_scene_file(std::string(GRIP_SOURCE_DIR) +
                                       "/inputs/examples/viscoelastic_block.yaml");
  s["element"]["formulation"] = formulation;
  s["time"]["end"] = 0.02;
  s["output"]["checkpoint_interval"] = 0.01;
  s["output"]["history_interval"] = 2e-4;
  return grip::resolve_scene(s);
}

// rows of `b` (which may start later: a restart) against the same rows of `a`
double worst(const grip::RunResult& a, const grip::RunResult& b) {
  EXPECT_EQ(a.columns, b.columns);
  EXPECT_FALSE(b.history.empty());
  const size_t offset = a.history.size() - b.history.size();
  double w = 0;
  for (size_t c = 0; c < a.columns.size(); ++c) {
    if (a.columns[c] == "energy_error") continue;  // a ratio of round-off early on
    const std::string n = a.columns[c];
    const bool vec = n.rfind("reaction_", 0) == 0;
    double scale = 0;
    for (size_t k = 0; k < a.columns.size(); ++k)
      if (vec ? a.columns[k].rfind(n.substr(0, n.size() - 1), 0) == 0 : k == c)
        for (const auto& row : a.history) scale = std::max(scale, std::abs(row[k]));
    if (scale == 0) continue;
    for (size_t r = 0; r < b.history.size(); ++r) {
      const double d = std::abs(a.history[offset + r][c] - b.history[r][c]) / scale;
      EXPECT_LE(d, 1e-10) << n << " row " << offset + r;
      w = std::max(w, d);
    }
  }
  return w;
}

}  // namespace

TEST(ViscoelasticRanks, TwoRanksAndRestartsRepeatTheOneRankRun) {
  const int rank = Tpetra::getDefaultComm()->getRank();
  for (const std::string form : {"reduced", "fbar"}) {
    const fs::path base = fs::path(GRIP_BINARY_DIR) / "test_tmp" / ("viscoelastic_ranks_" + form);
    const fs::path mine = base / ("serial_" + std::to_string(rank));
    fs::remove_all(mine);
    grip::RunOptions serial;
    serial.serial = true;
    serial.output_dir = mine.string();
    const grip::RunResult one = grip::run_scene(scene(form), serial);
    ASSERT_GT(one.history.back()[one.column("viscoelastic_dissipation")], 0.0);
    grip::RunOptions two_o;
    two_o.output_dir = (base / "two").string();
    const grip::RunResult two = grip::run_scene(scene(form), two_o);
    EXPECT_EQ(two.ranks, 2);
    ASSERT_EQ(one.history.size(), two.history.size());
    const double w = worst(one, two);
    Tpetra::getDefaultComm()->barrier();
    // 1 -> 2 ranks and 2 -> 1 rank from the checkpoints at 10 ms
    grip::RunOptions re2;
    re2.write_files = false;
    re2.restart_dir = (base / "serial_0").string();
    const grip::RunResult r2 = grip::run_scene(scene(form), re2);
    grip::RunOptions re1;
    re1.serial = true;
    re1.write_files = false;
    re1.restart_dir = (base / "two").string();
    const grip::RunResult r1 = grip::run_scene(scene(form), re1);
    EXPECT_LT(r2.history.size(), one.history.size());  // it did start from the checkpoint
    const double w2 = worst(one, r2), w1 = worst(one, r1);
    if (rank == 0)
      std::printf(
          "%s: 2 ranks vs 1 %.2e; restarted 1 -> 2 %.2e, 2 -> 1 %.2e (of the column scales); "
          "viscoelastic_dissipation %.6g J\n",
          form.c_str(), w, w2, w1, one.history.back()[one.column("viscoelastic_dissipation")]);
  }
}
