#pragma once
// The free-rolling tire of inputs/tire/free_rolling.yaml on a coarse mesh (24 sectors, 4 cells
// across): inflated over 2 ms, loaded to 3871 N over 10 ms, rolled to 40 ms (a third of a
// revolution at 60 km/h), and the checks of its histories, shared by the 1-rank regression test
// and the 2-rank test.
//
// Requirements:
//   - finite histories and a closed energy balance (max energy error below 1e-3; measured
//     4.2e-5 on 1 rank, 8.8e-5 on 2);
//   - the physics is there: the rim moves down by more than 5 mm; the road carries the load
//     (mean normal force over the last 10 ms between 0.5 and 1.5 times 3871 N, a sanity bound:
//     measured 1.13 on 1 rank, 1.07 on 2: the 12 kg wheel on its damper overshoots after the
//     ramp and the coarse polygonal tire bounces facet after facet; the load itself is checked
//     on the full tire, docs/tire.md); the cords and the tread's Prony branches work (energies and
//     dissipation above zero); the free spin stays within 2 % of the initial 53.5 rad/s, as
//     its mean over the last 10 ms: after the load ramp the spin falls steadily (53.56 rad/s
//     at 12 ms, 52.57 at 40 ms on 1 rank and 52.37 on 2, which round-off takes 0.4 % apart;
//     the means 52.77 and 52.64, 0.25 % apart), so its last value carries the round-off of
//     the whole run;
//   - regression: quantities of the run against stored values (kReference, from this build on
//     1 rank). The rolling of a coarse tire amplifies round-off (a bouncing polygon with stick
//     and slip at its nodes): the same scene on 2 ranks, whose sums run in another order, ends
//     with the instantaneous normal force a factor 2.5 away and the contact area 37 % away, so
//     those are not compared; the quantities compared below differ between 1 and 2 ranks by
//     0.24 % (rim displacement), 0.51 % (rim reaction), 0.29 % (spin), 0.57 % (internal
//     energy), 0.52 % (kinetic energy), 1.8 % (viscoelastic dissipation), 1.0 % (belt
//     energy), 5.8 % (mean normal force); in two earlier calibrations of the scene 0.12, 0.05,
//     0.05, 0.37, 0.06, 1.3, 1.4, 6.7 % and 0.18, 0.24, 0.45, 0.28, 0.64, 0.73, 1.8, 3.4 %.
//     Tolerances: about 3 times the largest of those spreads, so that a
//     change of the physics of a few % is caught and round-off is not.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <tuple>
#include <vector>

#include "app/simulation.hpp"
#include "input/json_tree.hpp"

namespace grip::test {

inline Json coarse_rolling_tire() {
  Json s = read_scene_file(std::string(GRIP_SOURCE_DIR) + "/inputs/tire/free_rolling.yaml");
  Json& tire = s["mesh"]["tire"];  // the coarse mesh; the scene's other tire keys stay
  tire["cells_around"] = 24;
  tire["cells_across"] = 4;
  tire["cells_depth"] = 1;
  tire["cells_sidewall"] = 2;
  s["loads"]["inflation"]["amplitude"]["end"] = 0.002;
  s["rigid_bodies"]["rim"]["amplitude"]["start"] = 0.002;
  s["rigid_bodies"]["rim"]["amplitude"]["end"] = 0.012;
  s["time"]["end"] = 0.040;
  s["output"]["history_interval"] = 5e-4;
  s["output"]["field_interval"] = 1.0;
  return s;
}

/// mean of a column over the rows after t0
inline double mean_after(const RunResult& r, const std::string& col, double t0) {
  const int c = r.column(col), ct = r.column("time");
  double sum = 0;
  int n = 0;
  for (const auto& row : r.history)
    if (row[ct] > t0) sum += row[c], ++n;
  return n > 0 ? sum / n : NAN;
}

inline void check_coarse_rolling(const RunResult& r) {
  for (const auto& row : r.history)
    for (double v : row) ASSERT_TRUE(std::isfinite(v));
  const double Fn = mean_after(r, "normal_force", 0.030);
  std::printf("  %d steps, %.2f s, max energy error %.3g, mean normal force (last 10 ms) %.1f N\n",
              r.steps, r.wall_time_s, r.max_energy_error, Fn);
  EXPECT_LT(r.max_energy_error, 1e-3);
  EXPECT_LT(r.final_value("displacement_rim_z"), -0.005);
  EXPECT_NEAR(Fn, 3871.0, 0.5 * 3871.0);
  EXPECT_GT(r.final_value("membrane_energy_belts"), 0.0);
  EXPECT_GT(r.final_value("membrane_energy_body_ply"), 0.0);
  EXPECT_GT(r.final_value("viscoelastic_dissipation"), 0.0);
  EXPECT_NEAR(mean_after(r, "spin_rate_rim", 0.030), 53.5, 0.02 * 53.5);
  // stored values (1 rank, this build) and relative tolerances (see the file comment)
  const std::vector<std::tuple<const char*, double, double>> ref = {
      {"displacement_rim_z", -0.007195234773, 0.01},
      {"reaction_rim_z", -4177.855617, 0.015},
      {"spin_rate_rim", 52.65243956, 0.01},
      {"internal_energy", 46.7384826, 0.02},
      {"kinetic_energy", 2121.787385, 0.02},
      {"viscoelastic_dissipation", 11.13266705, 0.06},
      {"membrane_energy_belts", 12.31737665, 0.05}};
  for (const auto& [c, v, tol] : ref) {
    std::printf("    %s: %.10g (stored %.10g, %+.2e)\n", c, r.final_value(c), v,
                r.final_value(c) / v - 1);
    EXPECT_NEAR(r.final_value(c), v, tol * std::abs(v)) << c;
  }
  EXPECT_NEAR(Fn, 4388.5, 0.20 * 4388.5);
}

}  // namespace grip::test
