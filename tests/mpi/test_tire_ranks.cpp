// Requirement: a coarse tire of the tire generator (a few hundred elements, parts tread and
// carcass, bead held, inflation pressure on `inner`) runs a few steps on 1 rank and on 2 ranks
// with finite output, the pressure doing work, and the 2-rank history equal to the 1-rank one
// to 1e-10 of each column's scale. Both runs happen inside this 2-rank job: the reference with
// a serial communicator on each process, then the distributed one.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "app/simulation.hpp"
#include "input/json_tree.hpp"

namespace {

grip::Json tire_scene(const std::string& pattern) {
  return grip::Json::parse(R"({
    "mesh": {"generator": "tire",
             "tire": {"cells_around": 16, "cells_across": 4, "cells_depth": 1,
                      "cells_sidewall": 2},
             "pattern": )" +
                           pattern + R"(},
    "materials": {
      "tread_rubber": {"model": "neo_hookean", "density": 1150.0, "C10": 0.8e6,
                       "bulk_modulus": 80.0e6},
      "carcass_rubber": {"model": "neo_hookean", "density": 1200.0, "C10": 2.0e6,
                         "bulk_modulus": 200.0e6}},
    "parts": {"tread": {"elements": "tread", "material": "tread_rubber"},
              "carcass": {"elements": "carcass", "material": "carcass_rubber"}},
    "constraints": {"rim": {"nodes": "bead", "type": "displacement", "component": "all",
                            "value": 0.0}},
    "loads": {"inflation": {"surface": "inner", "value": 2.5e5,
                            "amplitude": {"type": "smooth_step", "start": 0.0, "end": 5e-5}}},
    "time": {"end": 5e-5},
    "output": {"history_interval": 5e-6}
  })");
}

class TireRanks : public ::testing::TestWithParam<std::string> {};

TEST_P(TireRanks, RunsFiniteAndTwoRanksMatchOne) {
  const std::string pattern = GetParam() == "smooth"
                                  ? R"({"type": "smooth"})"
                                  : R"({"type": "blocks", "grooves": 1, "pitches": 4})";
  const grip::Json scene = grip::resolve_scene(tire_scene(pattern));
  grip::RunOptions serial;
  serial.write_files = false;
  serial.serial = true;
  const grip::RunResult one = grip::run_scene(scene, serial);
  EXPECT_EQ(one.ranks, 1);
  grip::RunOptions dist;
  dist.write_files = false;
  const grip::RunResult two = grip::run_scene(scene, dist);
  EXPECT_EQ(two.ranks, 2);
  ASSERT_EQ(one.columns, two.columns);
  ASSERT_EQ(one.history.size(), two.history.size());
  EXPECT_GE(one.steps, 5);  // a few steps, not one
  EXPECT_EQ(one.steps, two.steps);
  // The rim's reaction is the sum of the inflation's nodal forces, of order p A_inner =
  // 2.5e5 Pa x 0.6 m^2 = 1.5e5 N, which cancel by the tire's symmetry: its components are
  // round-off (1e-11 N) with no relative accuracy of their own, compared against that sum.
  const double force_scale = 2.5e5 * 0.6;
  for (size_t c = 0; c < one.columns.size(); ++c) {
    double scale = one.columns[c].rfind("reaction_", 0) == 0 ? force_scale : 0.0;
    for (const auto& row : one.history) scale = std::max(scale, std::abs(row[c]));
    for (size_t r = 0; r < one.history.size(); ++r) {
      ASSERT_TRUE(std::isfinite(one.history[r][c])) << one.columns[c];
      ASSERT_TRUE(std::isfinite(two.history[r][c])) << one.columns[c];
      // the sums over ranks change only the order of additions: 1e-10 of the column's scale
      EXPECT_LE(std::abs(one.history[r][c] - two.history[r][c]), 1e-10 * scale + 1e-300)
          << one.columns[c] << " row " << r;
    }
  }
  // not vacuous: the inflation pressure does work on the carcass, both parts deform, and the
  // energy balance closes
  EXPECT_GT(one.final_value("external_work"), 0.0);
  EXPECT_GT(one.final_value("internal_energy_carcass"), 0.0);
  EXPECT_GT(one.final_value("internal_energy_tread"), 0.0);
  // the energy error of the last row (the run's max_energy_error starts at step 100)
  const double energy_error = one.final_value("energy_error");
  std::printf("%s: %d steps, external work %.4g J, energy error %.3g\n", GetParam().c_str(),
              one.steps, one.final_value("external_work"), energy_error);
  EXPECT_LT(energy_error, 1e-2);
}

INSTANTIATE_TEST_SUITE_P(Patterns, TireRanks, ::testing::Values("smooth", "blocks"));

}  // namespace
