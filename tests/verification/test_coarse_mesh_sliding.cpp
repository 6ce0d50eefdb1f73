// Coarse-mesh accuracy in steady sliding: the block of inputs/examples/block_slide.yaml (neo-
// Hookean 20 x 20 x 10 mm, 8 x 8 x 4 hex8, pressed with 120 N by a plate held in x and y, road
// sliding at 0.1 m/s from 3 ms, mass-proportional damping 6000 1/s, the damping above which
// F-bar slides steadily: docs/sliding_stability.md) with Coulomb friction mu = 0.6 (k = 0), run
// with each of the four hex8 formulations.
//
// Measured per formulation, over the window 40 ms < t <= 50 ms:
//  - mu_eff, the mean of the history column (200 rows), against mu = 0.6;
//  - the per-node normal contact forces, time-averaged over the frames of the window (every
//    0.5 ms: 20 frames; force = contact_pressure_nodal * contact_area_nodal), against those of
//    fbar on the same mesh: the RMS difference over the nodes in contact in either run,
//    relative to fbar's mean nodal force.
// Why that window: the block sticks while its shear builds up; the last contact node of the
// fbar run starts to slide at about 31 ms (assumed_strain: 29 ms). From then on every node
// slides with mu N and mu_eff approaches mu as the state left by the sticking phase relaxes
// (the deficit of fbar and assumed_strain alike: 0.4 % at 40 ms, 0.12 % at 50 ms, 0.03 % at
// 60 ms, a time constant of about 8 ms). 40-50 ms is the first 10 ms after one such time constant
// past full sliding: the run ends at 50 ms to keep the test short (four runs, 15 s on
// the shared 2-core machine).
// Requirement: assumed_strain within 0.5 % of mu and within 8 % RMS of fbar's nodal forces. The
// other three are recorded for the table of docs/verification.md (reduced at its default
// hourglass_stiffness 0.03 develops a spurious mode at the leading edge, docs/sliding_stability.md;
// its mu_eff is still falling in this window: 0.519 here, 0.493 over 45-60 ms there).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "app/simulation.hpp"
#include "tests/support/fields_reader.hpp"
#include "tests/support/record.hpp"

namespace {

constexpr double kMu = 0.6, kFrom = 0.040, kTo = 0.050, kFrameInterval = 5e-4,
                 kHistoryInterval = 5e-5;
// a history row or frame belongs to the window when its time lies in (from, to]: it is written
// at the first step at or past each multiple of its interval, so the bounds are taken half an
// interval late (the row of 40 ms, at 40 ms + a step, is not in the window)
bool in_window(double t, double interval) {
  return t > kFrom + 0.5 * interval && t <= kTo + 0.5 * interval;
}

struct Sliding {
  double mu_eff = 0, normal_force = 0, hourglass_share = 0, wall = 0;
  int rows = 0, frames = 0;
  std::vector<double> node_force;  ///< time-averaged normal force per node (N)
};

grip::Json sliding_scene(const std::string& form) {
  grip::Json s =
      grip::read_scene_file(std::string(GRIP_SOURCE_DIR) + "/inputs/examples/block_slide.yaml");
  s["element"] = {{"formulation", form}};
  s["contact"]["friction"]["k"] = 0.0;
  s["contact"]["friction"]["mu0"] = kMu;
  s["damping"]["mass_proportional"] = 6000.0;
  s["time"]["end"] = kTo;
  s["output"]["history_interval"] = kHistoryInterval;
  s["output"]["field_interval"] = kFrameInterval;
  s["output"]["fields"] = {"contact_pressure_nodal", "contact_area_nodal"};
  return s;
}

Sliding run_sliding(const std::string& form) {
  const std::string dir = std::string(GRIP_BINARY_DIR) + "/test_tmp/coarse_mesh_sliding_" + form;
  std::filesystem::remove_all(dir);
  grip::RunOptions o;
  o.output_dir = dir;
  o.serial = true;
  const grip::RunResult r = grip::run_scene(grip::resolve_scene(sliding_scene(form)), o);
  Sliding out;
  out.wall = r.wall_time_s;
  const int ct = r.column("time"), cm = r.column("mu_eff"), cn = r.column("normal_force"),
            ch = r.column("hourglass_energy"), ci = r.column("internal_energy");
  for (const auto& row : r.history)
    if (in_window(row[ct], kHistoryInterval)) {
      out.mu_eff += row[cm];
      out.normal_force += row[cn];
      out.hourglass_share += row[ch] / row[ci];
      ++out.rows;
    }
  if (out.rows > 0) {
    out.mu_eff /= out.rows;
    out.normal_force /= out.rows;
    out.hourglass_share /= out.rows;
  }
  const grip_test::Frames f =
      grip_test::read_frames(dir + "/fields.h5", {"contact_pressure_nodal", "contact_area_nodal"});
  for (size_t k = 0; k < f.time.size(); ++k) {
    if (!in_window(f.time[k], kFrameInterval) || (k > 0 && f.time[k] == f.time[k - 1])) continue;
    const std::vector<double>&p = f.fields[0][k], &a = f.fields[1][k];
    if (out.node_force.empty()) out.node_force.assign(p.size(), 0.0);
    for (size_t i = 0; i < p.size(); ++i) out.node_force[i] += p[i] * a[i];
    ++out.frames;
  }
  for (double& x : out.node_force) x /= out.frames;
  return out;
}

// RMS of (f - ref) over the nodes in contact in either, relative to ref's mean nodal force
double rms_difference(const std::vector<double>& f, const std::vector<double>& ref) {
  double sq = 0, sum_ref = 0;
  int n = 0, n_ref = 0;
  for (size_t i = 0; i < ref.size(); ++i) {
    if (ref[i] > 0) sum_ref += ref[i], ++n_ref;
    if (ref[i] > 0 || f[i] > 0) sq += (f[i] - ref[i]) * (f[i] - ref[i]), ++n;
  }
  return n_ref > 0 && n > 0 ? std::sqrt(sq / n) / (sum_ref / n_ref) : NAN;
}

int in_contact(const std::vector<double>& f) {
  int n = 0;
  for (double x : f) n += x > 0;
  return n;
}

TEST(CoarseMeshSliding, SlidingBlockAgainstFbar) {
  const Sliding ref = run_sliding("fbar");
  // the window holds what it should (not vacuous): 200 history rows, 20 frames, the 120 N of
  // the plate carried by the contact nodes (their sum against the history's normal force)
  ASSERT_EQ(ref.frames, 20);
  ASSERT_GE(ref.rows, 199);
  double sum_ref = 0;
  for (double x : ref.node_force) sum_ref += x;
  EXPECT_NEAR(ref.normal_force, 120.0, 0.6);
  EXPECT_NEAR(sum_ref, ref.normal_force, 0.005 * ref.normal_force);
  EXPECT_GE(in_contact(ref.node_force), 60);
  for (const char* form : {"fbar", "assumed_strain", "one_point_fbar", "reduced", "full"}) {
    const std::string fs = form;
    const Sliding s = fs == "fbar" ? ref : run_sliding(fs);
    ASSERT_EQ(s.node_force.size(), ref.node_force.size());
    const double dmu = s.mu_eff / kMu - 1, rms = rms_difference(s.node_force, ref.node_force);
    std::printf(
        "  %-15s mu_eff %.5f (%+.3f %%), nodal normal force RMS vs fbar %.4f, "
        "%d nodes in contact, hourglass share %.3g, %.1f s\n",
        form, s.mu_eff, 100 * dmu, rms, in_contact(s.node_force), s.hourglass_share, s.wall);
    const std::string cs = "sliding block 8 x 8 x 4, " + fs;
    if (fs == "assumed_strain" || fs == "one_point_fbar") {
      // 0.5 %: fbar's own mean over the window is 0.22 % low (the relaxation above)
      EXPECT_LE(std::abs(dmu), 0.005);
      EXPECT_LE(rms, 0.08);
      grip::test::record(cs, "mu_eff / mu - 1", dmu, 0.005).note("the required 0.5 %");
      grip::test::record(cs, "nodal normal force RMS vs fbar / mean", rms, 0.08)
          .note("the required 8 %");
    } else {
      grip::test::record(cs, "mu_eff / mu - 1", dmu, NAN).info();
      if (fs != "fbar")
        grip::test::record(cs, "nodal normal force RMS vs fbar / mean", rms, NAN).info();
    }
    grip::test::record(cs, "hourglass / internal energy", s.hourglass_share, NAN).info();
  }
}

}  // namespace
