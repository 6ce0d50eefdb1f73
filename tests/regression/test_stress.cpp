// Requirement: the stiff and extreme scenes of inputs/stress/ either finish
// with finite outputs and an energy error under the scene's limit, or stop with a
// NumericalFailure (exit 3) whose message is one line naming the cause; and each watchdog
// (penetration, temperature, WLF clamps, energy) stops a run that passes its scene key.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "app/simulation.hpp"
#include "common/error.hpp"

namespace fs = std::filesystem;

namespace {

grip::Json load(const std::string& name) {
  return grip::read_scene_file(std::string(GRIP_SOURCE_DIR) + "/inputs/stress/" + name + ".yaml");
}

grip::RunOptions quiet() {
  grip::RunOptions o;
  o.write_files = false;
  return o;
}

// the message of the NumericalFailure a run stops with ("" if it finishes)
std::string failure(const grip::Json& scene) {
  try {
    grip::run_scene(grip::resolve_scene(scene), quiet());
  } catch (const grip::NumericalFailure& e) {
    return e.what();
  }
  return "";
}

}  // namespace

class StressScenes : public ::testing::TestWithParam<std::string> {};

TEST_P(StressScenes, FinishFiniteOrStopWithOneLine) {
  const grip::Json scene = grip::resolve_scene(load(GetParam()));
  try {
    const grip::RunResult r = grip::run_scene(scene, quiet());
    ASSERT_FALSE(r.history.empty());
    for (const auto& row : r.history)
      for (size_t c = 0; c < row.size(); ++c)
        ASSERT_TRUE(std::isfinite(row[c])) << r.columns[c] << " at t = " << row[0];
    EXPECT_LT(r.max_energy_error, scene.at("watchdog").at("energy_error").get<double>());
    std::printf("%s: finished, %d steps, energy error %.2e, penetration %.2e, %.2f s\n",
                GetParam().c_str(), r.steps, r.max_energy_error, r.max_penetration, r.wall_time_s);
  } catch (const grip::NumericalFailure& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
    EXPECT_NE(m.find("step"), std::string::npos) << m;
    std::printf("%s: stopped: %s\n", GetParam().c_str(), m.c_str());
  }
}

INSTANTIATE_TEST_SUITE_P(Inputs, StressScenes,
                         ::testing::Values("high_load", "fast_hot", "steep_k", "pcam_alpha_1000",
                                           "stiff_penalty", "incompressible", "wlf_pole",
                                           "thin_cells"));

TEST(Watchdogs, PenetrationOfASoftPenalty) {
  grip::Json s = load("high_load");
  s["contact"]["penalty_scale"] = 1e-3;  // 10^4 softer: the block sinks into the road
  const std::string m = failure(s);
  std::printf("%s\n", m.c_str());
  EXPECT_NE(m.find("penetrates the master by"), std::string::npos) << m;
  EXPECT_NE(m.find("scene.watchdog.penetration = 0.5"), std::string::npos) << m;
  EXPECT_NE(m.find("node "), std::string::npos) << m;
  EXPECT_NE(m.find("(raise scene.contact.penalty_scale)"), std::string::npos) << m;
}

// A road placed above the block's bottom: the block starts inside the master, and the message
// says so instead of asking for a stiffer penalty.
TEST(Watchdogs, PenetrationAtTheStart) {
  grip::Json s = load("high_load");
  s["rigid_surfaces"]["road"]["point"] = grip::Json::parse("[0, 0, 0.004]");
  const std::string m = failure(s);
  std::printf("%s\n", m.c_str());
  EXPECT_NE(m.find("at step 0, t = 0 s (the body starts inside the master"), std::string::npos)
      << m;
}

TEST(Watchdogs, SurfaceTemperature) {
  grip::Json s = load("fast_hot");
  s["watchdog"]["max_temperature"] = 320.0;  // the flash temperature passes 400 K
  const std::string m = failure(s);
  std::printf("%s\n", m.c_str());
  EXPECT_NE(m.find("above scene.watchdog.max_temperature = 320.0 K"), std::string::npos) << m;
}

TEST(Watchdogs, WlfPoleClamps) {
  // T_ref 101 K above T0 (the pole is 101.6 K below T_ref); a cold road (283 K) through a
  // contact conductance cools the surface past the pole, and the watchdog allows no clamp
  grip::Json s = load("wlf_pole");
  s["contact"]["friction"]["rate_temperature"]["T_ref"] = 293.15 + 101.0;
  s["thermal"]["road_temperature"] = 283.15;
  s["thermal"]["road_conductance"] = 1e5;
  s["watchdog"]["wlf_clamps"] = 0;
  const std::string m = failure(s);
  std::printf("%s\n", m.c_str());
  EXPECT_NE(m.find("within 1 % of C2 of the WLF pole -C2"), std::string::npos) << m;
  EXPECT_NE(m.find("scene.watchdog.wlf_clamps = 0"), std::string::npos) << m;
}

// The first contact of a moving road with a block at rest: the balance error's spike at that
// row (0.61, over the default limit 0.5) passes and the run finishes; the error then falls as
// the road's work grows (the undamped block bounces, each contact adding its one-step error of
// about 1e-5 J: measured 0.040 at 1.6 ms, 0.012 at the end).
TEST(Watchdogs, EnergySpikeAtAFirstContactPasses) {
  const grip::Json s = grip::resolve_scene(load("road_meets_block"));
  const grip::RunResult r = grip::run_scene(s, quiet());
  EXPECT_GT(r.max_energy_error, 0.5);  // the spike is there, and reported
  const int ct = r.column("time"), ce = r.column("energy_error");
  size_t mid = 0;
  while (r.history[mid][ct] < 1.6e-3) ++mid;
  EXPECT_LT(r.history.back()[ce], 0.5 * r.history[mid][ce]);
  EXPECT_LT(r.history.back()[ce], 0.05);
}

TEST(Watchdogs, EnergyBalance) {
  grip::Json s = load("stiff_penalty");
  s["watchdog"]["energy_error"] = 1e-3;  // the stiff penalty's balance error exceeds it
  const std::string m = failure(s);
  std::printf("%s\n", m.c_str());
  EXPECT_NE(m.find("energy balance error"), std::string::npos) << m;
}

// A force of 1 MN on the 20 x 20 mm top plate of block_compress (2.5 GPa on rubber of
// K = 50 MPa) drives the plate through the block: the elements under it are crushed and turned
// inside out, their stable step falls without bound and the run would go on for millions of
// steps. The watchdog stops it when the stable step is below min_dt_ratio of the first one, and
// names the element that sets it; min_dt_ratio = 0 turns it off (the run then reaches
// time.max_steps).
TEST(Watchdogs, TimeStepCollapse) {
  grip::Json s =
      grip::read_scene_file(std::string(GRIP_SOURCE_DIR) + "/inputs/examples/block_compress.yaml");
  s["constraints"]["top_plate"]["force"] = grip::Json::parse("[0, 0, -1.0e6]");
  const std::string m = failure(s);
  std::printf("%s\n", m.c_str());
  EXPECT_NE(m.find("the stable time step fell to"), std::string::npos) << m;
  EXPECT_NE(m.find("(scene.watchdog.min_dt_ratio = 0.001)"), std::string::npos) << m;
  EXPECT_NE(m.find("; element "), std::string::npos) << m;
  EXPECT_EQ(m.find('\n'), std::string::npos) << m;
  // the ratio printed is at most the limit (rounded to 2 digits)
  const size_t at = m.find(" s, ") + 4;
  EXPECT_LE(std::stod(m.substr(at)), 1.0e-3) << m;

  // with a contact pair (a road far below the sides): its penalty springs lower every step,
  // but the element is still what collapses, and the line names it
  grip::Json c = s;
  c["rigid_surfaces"] =
      grip::Json::parse(R"({"road": {"type": "plane", "point": [0, 0, -1], "normal": [0, 0, 1]}})");
  c["contact"] = grip::Json::parse(R"({"slave": ["sides"], "master": "road"})");
  const std::string mc = failure(c);
  std::printf("%s\n", mc.c_str());
  EXPECT_NE(mc.find("; element "), std::string::npos) << mc;
  EXPECT_NE(mc.find(" has the smallest step ("), std::string::npos) << mc;

  s["watchdog"]["min_dt_ratio"] = 0.0;
  s["time"]["max_steps"] = 6000;       // past the step where the watchdog stopped (about 4000)
  const std::string off = failure(s);  // max_steps stops with a NumericalFailure too
  std::printf("%s\n", off.c_str());
  EXPECT_EQ(off.find("the stable time step fell"), std::string::npos) << off;
  EXPECT_NE(off.find("max_steps"), std::string::npos) << off;
}
