// Requirement: with output.checkpoint_interval a run writes checkpoints; a run restarted from
// the last one continues to time.end and gives the same result as the run that was never
// interrupted. Scene: the PCAM paper's sliding block (rigid plate, contact with friction
// and PCAM, damping), checkpoints every 2 ms over 6 ms; the restart must repeat the history of
// the uninterrupted run bit for bit (the checkpoint holds the whole state at the top of a
// step: positions, velocities, the plate, the contact's elastic slip and energies, the energy
// accumulators and the output clocks; with the thermal model also CVODE's unknowns, the forcing
// and the energy bookkeeping of the last sync).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/simulation.hpp"
#include "common/error.hpp"
#include "nlohmann/json.hpp"
#include "tests/support/fields_reader.hpp"

namespace fs = std::filesystem;

namespace {

const fs::path kDir = fs::path(GRIP_BINARY_DIR) / "test_tmp" / "restart";

grip::Json scene(const std::string& file = "/inputs/paper/block_sliding.yaml") {
  grip::Json s = grip::read_scene_file(std::string(GRIP_SOURCE_DIR) + file);
  s["time"]["end"] = 0.006;
  s["output"]["checkpoint_interval"] = 0.002;
  s["output"]["checkpoint_at_end"] = false;  // restart from the interval checkpoint
  s["output"]["history_interval"] = 1e-4;
  return grip::resolve_scene(s);
}

std::vector<std::string> lines(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::string> out;
  std::string l;
  while (std::getline(in, l)) out.push_back(l);
  return out;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The frame times fields.xdmf names.
std::vector<double> xdmf_times(const fs::path& dir) {
  const std::string x = slurp(dir / "fields.xdmf");
  std::vector<double> t;
  const std::string key = "<Time Value=\"";
  for (size_t p = 0; (p = x.find(key, p)) != std::string::npos; p += key.size())
    t.push_back(std::stod(x.substr(p + key.size())));
  return t;
}

nlohmann::json summary(const fs::path& dir) {
  std::ifstream in(dir / "summary.json");
  return nlohmann::json::parse(in);
}

}  // namespace

void restart_matches(const std::string& file, const fs::path& dir,
                     const std::string& linear_solver = "") {
  fs::remove_all(dir);
  grip::Json sc = scene(file);
  if (!linear_solver.empty()) sc["thermal"]["cvode"]["linear_solver"] = linear_solver;
  grip::RunOptions full;
  full.output_dir = (dir / "full").string();
  const grip::RunResult a = grip::run_scene(sc, full);
  ASSERT_TRUE(fs::exists(dir / "full" / "checkpoint" / "checkpoint.h5"));
  fs::copy(dir / "full", dir / "from", fs::copy_options::recursive);
  grip::RunOptions re;
  re.output_dir = (dir / "re").string();
  re.restart_dir = (dir / "from").string();
  const grip::RunResult b = grip::run_scene(sc, re);
  EXPECT_EQ(b.steps, a.steps);
  const auto la = lines(dir / "full" / "history.csv"), lb = lines(dir / "re" / "history.csv");
  ASSERT_EQ(la.size(), lb.size());
  for (size_t i = 0; i < la.size(); ++i) EXPECT_EQ(la[i], lb[i]) << "row " << i;
}

TEST(Restart, ThermalSceneContinuesBitForBit) {
  // the heated strip: CVODE restarts at every change of the forcing, so a restart from the
  // checkpointed unknowns at the last sync repeats the uninterrupted run exactly
  restart_matches("/inputs/studies/scenes/heated_strip.yaml", kDir / "thermal");
  // the columns solver refactors its blocks after the load as after any restart
  restart_matches("/inputs/studies/scenes/heated_strip.yaml", kDir / "thermal_columns", "columns");
}

// The checkpoint's temperatures and heat totals hold for its thermal material, partition and
// columns: a restart that changes one is refused naming the key (it mixed old and new values:
// closure error 0.13 with beta 0.2 -> 0.8); the road, the air, the coupling interval and the
// solver may change, and the heat balance still closes.
TEST(Restart, ThermalBranchKeepsTheHeatBalance) {
  const fs::path dir = kDir / "thermal_branch";
  fs::remove_all(dir);
  grip::Json sc = scene("/inputs/studies/scenes/heated_strip.yaml");
  grip::RunOptions full;
  full.output_dir = (dir / "full").string();
  grip::run_scene(sc, full);
  auto restarted = [&](const std::string& section, const std::string& key, const grip::Json& v,
                       std::string* error) {
    grip::Json s = sc;
    (section.empty() ? s["thermal"] : s["thermal"][section])[key] = v;
    s["time"]["end"] = 1.5 * sc["time"]["end"].get<double>();
    grip::RunOptions re;
    re.output_dir = (dir / ("re_" + key)).string();
    re.restart_dir = (dir / "full").string();
    try {
      return grip::run_scene(grip::resolve_scene(s), re);
    } catch (const grip::InputError& e) {
      *error = e.what();
    }
    return grip::RunResult();
  };
  std::string e;
  restarted("", "density", 2200.0, &e);
  EXPECT_NE(e.find("the checkpoint is of another scene: thermal.density 1100.0 (this scene: "
                   "2200.0); the checkpoint's temperatures"),
            std::string::npos)
      << e;
  e.clear();
  restarted("", "initial_temperature", 320.0, &e);
  EXPECT_NE(e.find("thermal.initial_temperature"), std::string::npos) << e;
  e.clear();
  restarted("columns", "cells", 10, &e);
  EXPECT_NE(e.find("thermal.columns.cells 40 (this scene: 10)"), std::string::npos) << e;
  // allowed: a hotter road seen through a conductance, a longer coupling interval
  e.clear();
  grip::Json road = sc;
  road["thermal"]["road_temperature"] = 330.0;
  road["thermal"]["road_conductance"] = 1.0e4;
  road["thermal"]["coupling_interval"] = 2.0 * sc["thermal"]["coupling_interval"].get<double>();
  road["time"]["end"] = 1.5 * sc["time"]["end"].get<double>();
  grip::RunOptions re;
  re.output_dir = (dir / "re_road").string();
  re.restart_dir = (dir / "full").string();
  const grip::RunResult r = grip::run_scene(grip::resolve_scene(road), re);
  // the closure (dissipation - stored - to road - losses) / dissipation of the whole run, as
  // an uninterrupted run closes it: to round-off of the energy sums
  EXPECT_LT(std::abs(r.thermal.at("closure_error").get<double>()), 1e-9) << r.thermal.dump();
}

TEST(Restart, ContinuesBitForBit) {
  fs::remove_all(kDir / "full");
  fs::remove_all(kDir / "from");
  fs::remove_all(kDir / "re");
  grip::RunOptions full;
  full.output_dir = (kDir / "full").string();
  const grip::RunResult a = grip::run_scene(scene(), full);
  ASSERT_TRUE(fs::exists(kDir / "full" / "checkpoint" / "checkpoint.h5"));
  // the checkpoint holds the state of the last checkpoint time (4 ms): restart from a copy
  fs::copy(kDir / "full", kDir / "from", fs::copy_options::recursive);
  grip::RunOptions re;
  re.output_dir = (kDir / "re").string();
  re.restart_dir = (kDir / "from").string();
  const grip::RunResult b = grip::run_scene(scene(), re);
  EXPECT_LT(b.steps, a.steps + 1);
  EXPECT_EQ(b.steps, a.steps);  // the step counter continues
  // history.csv of the restarted run: the rows before the checkpoint copied, the rest computed
  const auto la = lines(kDir / "full" / "history.csv"), lb = lines(kDir / "re" / "history.csv");
  ASSERT_EQ(la.size(), lb.size());
  for (size_t i = 0; i < la.size(); ++i) EXPECT_EQ(la[i], lb[i]) << "row " << i;
  // the computed part, in memory: only rows after the checkpoint, equal to the full run's tail
  ASSERT_FALSE(b.history.empty());
  EXPECT_GT(b.history.front()[0], 0.0039);
  const auto& last_a = a.history.back();
  const auto& last_b = b.history.back();
  for (size_t c = 0; c < last_a.size(); ++c) EXPECT_EQ(last_a[c], last_b[c]) << a.columns[c];
  EXPECT_GT(a.final_value("friction_force_x"), 10.0);  // not vacuous: the block slides
  // summary.json says where the run continued from: the checkpoint at 4 ms, its step
  const auto s = summary(kDir / "re");
  ASSERT_TRUE(s.contains("restarted_from")) << s.dump();
  EXPECT_EQ(s["restarted_from"]["directory"], (kDir / "from").string());
  // the checkpoint is at the top of the first step at or after 4 ms (steps of about 2.7 us)
  const double t_from = s["restarted_from"]["time"];
  EXPECT_GE(t_from, 0.004);
  EXPECT_LT(t_from, 0.004 + 1e-5);
  const int step_from = s["restarted_from"]["step"];
  EXPECT_GT(step_from, 1000);
  EXPECT_LE(step_from, b.history.front()[a.column("step")]);
  EXPECT_FALSE(summary(kDir / "full").contains("restarted_from"));
  // fields.xdmf of the restarted run names the frames before the checkpoint (0 and 3 ms, copied
  // from the earlier fields.h5) and after it (6 ms): the uninterrupted run's frames
  const auto ta = xdmf_times(kDir / "full"), tb = xdmf_times(kDir / "re");
  ASSERT_EQ(ta.size(), 3u);
  EXPECT_EQ(tb, ta);
  for (int f = 0; f < 3; ++f) {
    char name[64];
    std::snprintf(name, sizeof name, "/frame_%06d/displacement", f);
    hid_t fa = H5Fopen((kDir / "full" / "fields.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    hid_t fb = H5Fopen((kDir / "re" / "fields.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    ASSERT_GE(fa, 0);
    ASSERT_GE(fb, 0);
    EXPECT_EQ(grip_test::read_dataset(fa, name), grip_test::read_dataset(fb, name)) << name;
    H5Fclose(fa);
    H5Fclose(fb);
  }
}

// Requirement: a new run (no --restart) into a directory leaves nothing of an earlier run that
// a later --restart could continue from. Run A writes checkpoints; run B, another scene (mu0
// 0.9 instead of 0.6, same mesh, so the checkpoint's fingerprint would match), runs into the
// same directory without checkpoints: a --restart of it is refused. With checkpoints, B's
// restart continues B (its history byte for byte), not A.
TEST(Restart, ANewRunLeavesNoCheckpointOfAnEarlierRun) {
  const fs::path dir = kDir / "splice";
  fs::remove_all(dir);
  grip::RunOptions into;
  into.output_dir = (dir / "run").string();
  const grip::RunResult a = grip::run_scene(scene(), into);
  ASSERT_TRUE(fs::exists(dir / "run" / "checkpoint" / "checkpoint.h5"));
  grip::Json other = scene();
  other["contact"]["friction"]["mu0"] = 0.9;
  other["output"]["checkpoint_interval"] = 0.0;
  const grip::RunResult b = grip::run_scene(other, into);
  EXPECT_FALSE(fs::exists(dir / "run" / "checkpoint"));
  grip::RunOptions re;
  re.output_dir = (dir / "re").string();
  re.restart_dir = (dir / "run").string();
  try {
    grip::run_scene(other, re);
    ADD_FAILURE() << "restarted from the checkpoint of an earlier run";
  } catch (const grip::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no checkpoint ("), std::string::npos) << e.what();
  }
  // B with checkpoints: the restart continues B
  other["output"]["checkpoint_interval"] = 0.002;
  const grip::RunResult b2 = grip::run_scene(other, into);
  const grip::RunResult c = grip::run_scene(other, re);
  EXPECT_EQ(slurp(dir / "re" / "history.csv"), slurp(dir / "run" / "history.csv"));
  EXPECT_EQ(c.history.back(), b2.history.back());
  // not vacuous: A and B differ (the friction force follows mu0)
  EXPECT_GT(b.final_value("friction_force_x"), 1.3 * a.final_value("friction_force_x"));
}

// A restart into the directory it continues keeps the checkpoint it started from until it
// writes its own (the same run), and its history and frames are the uninterrupted run's.
TEST(Restart, InPlaceContinuesTheSameRun) {
  const fs::path dir = kDir / "in_place";
  fs::remove_all(dir);
  grip::RunOptions full;
  full.output_dir = (dir / "full").string();
  grip::run_scene(scene(), full);
  fs::copy(dir / "full", dir / "run", fs::copy_options::recursive);
  grip::RunOptions re;
  re.output_dir = (dir / "run").string();
  re.restart_dir = (dir / "run").string();
  grip::run_scene(scene(), re);
  EXPECT_EQ(slurp(dir / "run" / "history.csv"), slurp(dir / "full" / "history.csv"));
  EXPECT_EQ(xdmf_times(dir / "run"), xdmf_times(dir / "full"));
  EXPECT_TRUE(fs::exists(dir / "run" / "checkpoint" / "checkpoint.h5"));
  // grip.log: the first run's lines, then the restart's
  const std::string log = slurp(dir / "run" / "grip.log");
  const size_t first = log.find("finished: status ok"), second = log.find("restart from");
  EXPECT_NE(first, std::string::npos);
  EXPECT_NE(second, std::string::npos);
  EXPECT_LT(first, second);
}

TEST(Restart, MissingCheckpointIsAnInputError) {
  grip::RunOptions re;
  re.write_files = false;
  re.restart_dir = (kDir / "nowhere").string();
  try {
    grip::run_scene(scene(), re);
    ADD_FAILURE() << "no error";
  } catch (const grip::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no checkpoint ("), std::string::npos) << e.what();
  }
}

// A checkpoint names what it belongs to: another scene or an older format is refused with one
// line naming what differs.
TEST(Restart, RefusesWhatDoesNotMatch) {
  const fs::path dir = kDir / "refuse";
  fs::remove_all(dir);
  grip::RunOptions full;
  full.output_dir = (dir / "full").string();
  grip::run_scene(scene(), full);
  auto error = [&](const grip::Json& s, const fs::path& from) {
    grip::RunOptions re;
    re.write_files = false;
    re.restart_dir = from.string();
    try {
      grip::run_scene(s, re);
    } catch (const grip::InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  // another mesh (8 x 8 x 3 -> 8 x 8 x 4 cells): the first count that differs is named
  grip::Json other = scene();
  other["mesh"]["cells"] = grip::Json::array({8, 8, 4});
  const std::string m = error(other, dir / "full");
  EXPECT_NE(m.find("the checkpoint is of another scene: elements 192 (this scene: 256)"),
            std::string::npos)
      << m;
  // another constraint name
  grip::Json renamed = scene();
  renamed["constraints"]["plate"] = renamed["constraints"]["top_plate"];
  renamed["constraints"].erase("top_plate");
  EXPECT_NE(error(grip::resolve_scene(renamed), dir / "full")
                .find("constraints top_plate (this scene: plate)"),
            std::string::npos);
  // an older format: one positional .bin file per rank
  fs::create_directories(dir / "old" / "checkpoint");
  std::ofstream(dir / "old" / "checkpoint" / "rank_0_of_1.bin") << "x";
  EXPECT_NE(error(scene(), dir / "old").find("the checkpoint is of an older format"),
            std::string::npos);
}

// output.checkpoint_at_end (the default): a finished run leaves a checkpoint of its end, so that
// it can be continued with a later time.end: the continued run starts at the first run's end
// (to 1e-12 s) and reaches the new one.
TEST(Restart, FinishedRunContinuesFromItsEnd) {
  fs::remove_all(kDir / "short");
  fs::remove_all(kDir / "longer");
  grip::Json s = scene();
  s["output"]["checkpoint_at_end"] = true;
  s["time"]["end"] = 0.005;  // not a multiple of the 2 ms interval
  grip::RunOptions a;
  a.output_dir = (kDir / "short").string();
  grip::run_scene(s, a);
  s["time"]["end"] = 0.006;
  grip::RunOptions b;
  b.output_dir = (kDir / "longer").string();
  b.restart_dir = a.output_dir;
  const grip::RunResult r = grip::run_scene(s, b);
  const auto sj = summary(kDir / "longer");
  ASSERT_TRUE(sj.contains("restarted_from")) << sj.dump();
  EXPECT_NEAR(sj["restarted_from"]["time"].get<double>(), 0.005, 1e-12);
  EXPECT_NEAR(r.history.back()[r.column("time")], 0.006, 1e-12);
}

namespace {

/// The named node field of the last frame of DIR/fields.h5, and of every frame.
grip_test::Frames window_frames(const fs::path& dir) {
  return grip_test::read_frames((dir / "fields.h5").string(),
                                {"mean_contact_pressure", "frictional_energy_per_metre"});
}

grip::Json window_scene(double start, double end) {
  grip::Json s = scene();
  s["output"]["average_window"] = {{"start", start}, {"end", end}};
  s["output"]["field_interval"] = 5e-4;
  return grip::resolve_scene(s);
}

}  // namespace

// Requirement: output.average_window through a restart. A restart whose window differs from
// the checkpoint's and starts after it starts the window afresh: its maps equal those of a run
// that had that window from t = 0 (bit for bit: the mechanics is the same); one whose changed
// window started before the checkpoint is an input error (its sums before the checkpoint are
// not known; before, the old window's sums were carried into the new one, 2 times off on a
// tire). And the energy map is fixed once its window closes (its road-facing area is the
// window's own, not the whole run's, which keeps changing).
// A window that ends with the run holds the dissipation of its last step too: on the flat
// road at 1 m/s from 2.5 ms, with the window from then on (so that its road-facing area is the
// run's: nothing slid before), frictional_energy_per_metre x road_facing_area x travel sums to
// the window's dissipation (the frictional_dissipation column from its first step to the last)
// to 1.2e-4 (measured -7.5e-5: the stick springs' loading before the road moves gives the run's
// road-facing area a small share of the window's); the run's last step left out, it was
// -2.1e-4.
TEST(Restart, WindowEndingWithTheRunHasItsLastStep) {
  const fs::path dir = kDir / "window_end";
  fs::remove_all(dir);
  grip::RunOptions o;
  o.output_dir = (dir / "a").string();
  const grip::RunResult r = grip::run_scene(window_scene(0.0025, 0.006), o);
  const auto f = grip_test::read_frames((dir / "a" / "fields.h5").string(),
                                        {"frictional_energy_per_metre", "road_facing_area"});
  const int ct = r.column("time"), cd = r.column("frictional_dissipation");
  size_t first = 0;
  while (r.history[first][ct] < 0.0025 * (1 - 1e-12)) ++first;
  const double t0 = r.history[first][ct], E = r.history.back()[cd] - r.history[first][cd];
  const double travel = 1.0 * (0.006 - t0);
  double sum = 0;
  for (size_t i = 0; i < f.fields[0].back().size(); ++i)
    sum += f.fields[0].back()[i] * f.fields[1].back()[i] * travel;
  ASSERT_GT(E, 0.0);
  std::printf("window to the run's end: sum / dissipation - 1 = %.3e\n", sum / E - 1);
  EXPECT_NEAR(sum, E, 1.2e-4 * E);
}

TEST(Restart, ChangedAveragingWindow) {
  const fs::path dir = kDir / "window";
  fs::remove_all(dir);
  grip::RunOptions o;
  o.output_dir = (dir / "a").string();
  grip::run_scene(window_scene(0.001, 0.006), o);  // checkpoint at 4 ms, window since 1 ms
  o.output_dir = (dir / "b").string();
  grip::run_scene(window_scene(0.005, 0.006), o);  // the new window from t = 0
  grip::RunOptions re;
  re.output_dir = (dir / "r").string();
  re.restart_dir = (dir / "a").string();
  grip::run_scene(window_scene(0.005, 0.006), re);
  const grip_test::Frames fb = window_frames(dir / "b"), fr = window_frames(dir / "r");
  ASSERT_EQ(fb.time.size(), fr.time.size());
  double scale = 0;
  for (double v : fb.fields[1].back()) scale = std::max(scale, v);
  EXPECT_GT(scale, 0.0);  // not vacuous: the block dissipates in the window
  EXPECT_EQ(fr.fields[0].back(), fb.fields[0].back());
  EXPECT_EQ(fr.fields[1].back(), fb.fields[1].back());
  // a changed window that started before the checkpoint
  re.output_dir = (dir / "r2").string();
  try {
    grip::run_scene(window_scene(0.003, 0.006), re);
    ADD_FAILURE() << "no error";
  } catch (const grip::InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("scene.output.average_window: [0.003, 0.006] s differs "
                                          "from the checkpoint's [0.001, 0.006] s",
                                          0),
              0u)
        << e.what();
  }
  // the energy map after its window closed (4.5 ms): the same in every later frame
  o.output_dir = (dir / "c").string();
  grip::run_scene(window_scene(0.003, 0.0045), o);
  const grip_test::Frames fc = window_frames(dir / "c");
  size_t after = 0;
  for (size_t k = 0; k < fc.time.size(); ++k)
    if (fc.time[k] > 0.0046) {
      ++after;
      EXPECT_EQ(fc.fields[1][k], fc.fields[1].back()) << "frame at " << fc.time[k];
    }
  EXPECT_GE(after, 3u);
}
