// Requirement: the measurements of verification_test_coarse_mesh_sliding (mu_eff and the nodal
// normal forces contact_pressure_nodal * contact_area_nodal of the frames) are the same on 2
// ranks as on 1, to 1e-10 of their scale, for the two formulations that the other 2-rank tests
// do not run (assumed_strain, with its co-rotational stabilisation, and full). The scene is the
// sliding block of inputs/examples/block_slide.yaml (Coulomb, mu = 0.6, 6000 1/s) cut at 8 ms:
// pressed, and the road sliding from 3 ms with part of the bottom slipping. Both runs happen
// inside this 2-rank job: the reference with a serial communicator on each process.
#include <gtest/gtest.h>

#include <Tpetra_Core.hpp>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include "app/simulation.hpp"
#include "tests/support/fields_reader.hpp"
#include "tests/support/record.hpp"

namespace {

grip::Json sliding_scene(const std::string& form) {
  grip::Json s =
      grip::read_scene_file(std::string(GRIP_SOURCE_DIR) + "/inputs/examples/block_slide.yaml");
  s["element"] = {{"formulation", form}};
  s["contact"]["friction"]["k"] = 0.0;
  s["damping"]["mass_proportional"] = 6000.0;
  s["time"]["end"] = 0.008;
  s["output"]["field_interval"] = 0.002;
  s["output"]["fields"] = {"contact_pressure_nodal", "contact_area_nodal", "contact_status"};
  return s;
}

// the nodal normal forces of every frame, one after the other
std::vector<double> node_forces(const std::string& dir) {
  const grip_test::Frames f =
      grip_test::read_frames(dir + "/fields.h5", {"contact_pressure_nodal", "contact_area_nodal"});
  std::vector<double> out;
  for (size_t k = 0; k < f.time.size(); ++k)
    for (size_t i = 0; i < f.fields[0][k].size(); ++i)
      out.push_back(f.fields[0][k][i] * f.fields[1][k][i]);
  return out;
}

class SlidingRanks : public ::testing::TestWithParam<std::string> {};

TEST_P(SlidingRanks, MuEffAndNodalForcesEqualOneRank) {
  const int rank = Tpetra::getDefaultComm()->getRank();
  const grip::Json scene = grip::resolve_scene(sliding_scene(GetParam()));
  const std::string base = std::string(GRIP_BINARY_DIR) + "/test_tmp/sliding_ranks_" + GetParam();
  grip::RunOptions serial;
  serial.serial = true;
  serial.output_dir = base + "_serial_" + std::to_string(rank);  // one directory per process
  const grip::RunResult one = grip::run_scene(scene, serial);
  grip::RunOptions dist;
  dist.output_dir = base + "_2ranks";
  const grip::RunResult two = grip::run_scene(scene, dist);
  EXPECT_EQ(one.ranks, 1);
  EXPECT_EQ(two.ranks, 2);
  ASSERT_EQ(one.history.size(), two.history.size());
  const int cm = one.column("mu_eff"), cn = one.column("normal_force");
  double worst_mu = 0;
  for (size_t r = 0; r < one.history.size(); ++r)
    worst_mu = std::max(worst_mu, std::abs(one.history[r][cm] - two.history[r][cm]));
  EXPECT_LE(worst_mu, 1e-10 * 0.6);
  // not vacuous: the block is pressed and the road drags it
  EXPECT_NEAR(one.final_value("normal_force"), 120.0, 5.0);
  EXPECT_GT(one.final_value("mu_eff"), 0.05);
  EXPECT_NEAR(two.history.back()[cn], one.history.back()[cn], 1e-10 * 120.0);
  if (rank == 0) {  // the 2-rank fields.h5 is written by rank 0
    const std::vector<double> f1 = node_forces(serial.output_dir),
                              f2 = node_forces(dist.output_dir);
    ASSERT_EQ(f1.size(), f2.size());
    ASSERT_FALSE(f1.empty());
    const double scale = *std::max_element(f1.begin(), f1.end());
    EXPECT_GT(scale, 1.0);  // the frames carry the contact forces (about 1.7 N a node)
    double worst = 0;
    for (size_t i = 0; i < f1.size(); ++i) worst = std::max(worst, std::abs(f1[i] - f2[i]));
    EXPECT_LE(worst, 1e-10 * scale);
    grip::test::record("sliding block 1 rank vs 2 ranks, " + GetParam(),
                       "worst nodal normal force difference / largest", worst / scale, 1e-10);
  }
  grip::test::record("sliding block 1 rank vs 2 ranks, " + GetParam(),
                     "worst mu_eff difference / mu", worst_mu / 0.6, 1e-10);
}

INSTANTIATE_TEST_SUITE_P(Formulations, SlidingRanks, ::testing::Values("assumed_strain", "full"));

// contact.pcam_floor: penetrated on 2 ranks: the node's penetrated projected area is a fourth
// area component assembled over ranks with the others; the PCAM areas of every frame (and
// mu_eff, with k = 0.3 so that the pressure enters mu) equal the 1-rank ones to 1e-10.
TEST(PcamFloorRanks, PenetratedFloorAreasEqualOneRank) {
  const int rank = Tpetra::getDefaultComm()->getRank();
  grip::Json raw = sliding_scene("reduced");
  raw["contact"]["area"] = "pcam";
  raw["contact"]["pcam_floor"] = "penetrated";
  raw["contact"]["friction"]["k"] = 0.3;
  raw["output"]["fields"] = {"contact_area", "contact_status"};
  const grip::Json scene = grip::resolve_scene(raw);
  const std::string base = std::string(GRIP_BINARY_DIR) + "/test_tmp/pcam_floor_ranks";
  grip::RunOptions serial;
  serial.serial = true;
  serial.output_dir = base + "_serial_" + std::to_string(rank);
  const grip::RunResult one = grip::run_scene(scene, serial);
  grip::RunOptions dist;
  dist.output_dir = base + "_2ranks";
  const grip::RunResult two = grip::run_scene(scene, dist);
  EXPECT_EQ(two.ranks, 2);
  ASSERT_EQ(one.history.size(), two.history.size());
  const int cm = one.column("mu_eff");
  double worst_mu = 0;
  for (size_t r = 0; r < one.history.size(); ++r)
    worst_mu = std::max(worst_mu, std::abs(one.history[r][cm] - two.history[r][cm]));
  EXPECT_LE(worst_mu, 1e-10);
  EXPECT_GT(one.final_value("mu_eff"), 0.05);  // the road drags the block
  if (rank == 0) {
    const grip_test::Frames f1 = grip_test::read_frames(serial.output_dir + "/fields.h5",
                                                        {"contact_area"}),
                            f2 = grip_test::read_frames(dist.output_dir + "/fields.h5",
                                                        {"contact_area"});
    ASSERT_EQ(f1.time.size(), f2.time.size());
    double scale = 0, worst = 0;
    for (size_t k = 0; k < f1.time.size(); ++k)
      for (size_t i = 0; i < f1.fields[0][k].size(); ++i) {
        scale = std::max(scale, f1.fields[0][k][i]);
        worst = std::max(worst, std::abs(f1.fields[0][k][i] - f2.fields[0][k][i]));
      }
    EXPECT_GT(scale, 0.0);
    EXPECT_LE(worst, 1e-10 * scale);
    grip::test::record("sliding block 1 rank vs 2 ranks, PCAM with the penetrated floor",
                       "worst PCAM area difference / largest", worst / scale, 1e-10);
  }
}

}  // namespace

namespace {

// output.average_window on 2 ranks: the window fields of the sliding block (reduced, the
// window [4, 8] ms while the road drags it) equal the 1-rank ones to 1e-9 of their scale; and a
// 2-rank run cut inside the window (at the step of the uninterrupted run nearest 6.5 ms, its
// checkpoint at its end) and continued to 8 ms ends with the fields of the uninterrupted run to
// 1e-9: the window's sums and its start are in the checkpoint.
std::vector<double> window_fields(const std::string& dir) {
  const grip_test::Frames f = grip_test::read_frames(
      dir + "/fields.h5",
      {"mean_contact_pressure", "mean_slip_rate", "frictional_energy_per_metre"});
  std::vector<double> out;
  for (int k = 0; k < 3; ++k)
    out.insert(out.end(), f.fields[k].back().begin(), f.fields[k].back().end());
  return out;
}

double worst_relative(const std::vector<double>& a, const std::vector<double>& b, size_t from,
                      size_t n) {
  double scale = 0, worst = 0;
  for (size_t i = from; i < from + n; ++i) scale = std::max(scale, std::abs(a[i]));
  for (size_t i = from; i < from + n; ++i) worst = std::max(worst, std::abs(a[i] - b[i]));
  return scale > 0 ? worst / scale : 1.0;
}

TEST(WindowRanks, WindowFieldsEqualOneRankAndSurviveARestart) {
  const int rank = Tpetra::getDefaultComm()->getRank();
  grip::Json s = sliding_scene("reduced");
  s["output"]["average_window"] = {{"start", 0.004}, {"end", 0.008}};
  s["output"]["fields"] = {"mean_contact_pressure", "mean_slip_rate",
                           "frictional_energy_per_metre"};
  s["output"]["checkpoint_interval"] = 1.0;  // only at the end
  const grip::Json scene = grip::resolve_scene(s);
  const std::string base = std::string(GRIP_BINARY_DIR) + "/test_tmp/window_ranks";
  grip::RunOptions serial;
  serial.serial = true;
  serial.output_dir = base + "_serial_" + std::to_string(rank);
  grip::run_scene(scene, serial);
  grip::RunOptions dist;
  dist.output_dir = base + "_2ranks";
  const grip::RunResult two = grip::run_scene(scene, dist);
  // the restart: the checkpoint of a run cut at a step time of the uninterrupted run (its end),
  // continued to 8 ms
  double t_cut = 0;
  for (const auto& row : two.history)
    if (std::abs(row[two.column("time")] - 0.0065) < std::abs(t_cut - 0.0065))
      t_cut = row[two.column("time")];
  grip::Json cut = s;
  cut["time"]["end"] = t_cut;
  grip::RunOptions first;
  first.output_dir = base + "_cut";
  grip::run_scene(grip::resolve_scene(cut), first);
  grip::RunOptions cont;
  cont.output_dir = base + "_continued";
  cont.restart_dir = first.output_dir;
  grip::run_scene(scene, cont);
  if (rank != 0) return;  // the 2-rank fields.h5 is written by rank 0
  const auto f1 = window_fields(serial.output_dir), f2 = window_fields(dist.output_dir),
             f3 = window_fields(cont.output_dir);
  ASSERT_EQ(f1.size(), f2.size());
  ASSERT_EQ(f1.size(), f3.size());
  const size_t n = f1.size() / 3;
  const char* names[3] = {"mean_contact_pressure", "mean_slip_rate", "frictional_energy_per_metre"};
  for (int k = 0; k < 3; ++k) {
    const double d12 = worst_relative(f1, f2, k * n, n), d23 = worst_relative(f2, f3, k * n, n);
    std::printf("  %s: 1 vs 2 ranks %.3g, restarted vs not %.3g (of the largest)\n", names[k], d12,
                d23);
    EXPECT_LE(d12, 1e-9) << names[k];
    EXPECT_LE(d23, 1e-9) << names[k];
    grip::test::record("average window, sliding block",
                       std::string(names[k]) + ": 1 vs 2 ranks / largest", d12, 1e-9);
  }
  // not vacuous: the block slides under pressure in the window
  double pmax = 0;
  for (size_t i = 0; i < n; ++i) pmax = std::max(pmax, f1[i]);
  EXPECT_GT(pmax, 1e5);
}

}  // namespace
