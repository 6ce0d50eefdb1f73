// Energy conservation of the explicit integrator in an undamped vibration.
//
// A neo-Hookean block (10 mm cube, 4 x 4 x 4 reduced hex8, C10 = 0.5e6, K = 50e6, rho = 1100,
// hourglass_stiffness 0.03) is bonded at `bottom` (displacement all = 0). A follower pressure
// p0 = 0.1 MPa on `top` rises with a smooth step over 0.05 ms - much shorter than the
// fundamental period (0.736 ms, measured below) - and then stays constant: the block vibrates
// about its loaded state with an amplitude as large as its static deflection, with no damping
// of any kind (bulk viscosity b1 = b2 = 0, no mass-proportional damping). The run covers 7.5 ms,
// i.e. 10 periods.
//
// The balance |KE + IE + D - W - E0| / max(KE, IE, |W|) of each row, with W the work of
// the pressure integrated (trapezoidal) from its actual power f_ext . v: the balance holds for
// a follower load whether or not the load is conservative, so it measures the time integration
// only. Requirement: below 0.5 % over the 10 periods.
//
// Time step: dt_safety = 0.5. Measured max energy_error (from step 100) against dt_safety, same
// scene: 0.5: 0.19 %, 0.6: 0.29 %, 0.7: 0.40 %, 0.75: 0.47 %, 0.8: 0.54 %, i.e. O(dt^2) as it
// must be for central differences (the error lives in the high modes the fast ramp excites).
// The default 0.9 is NOT stable for this mesh: the top corners are free, and for this nearly
// incompressible material (K/G = 50) the assembled mesh's critical step is 0.856 times the
// element estimate L/c_d (power iteration on M^-1 K; the run inverts an element for
// dt_safety >= 0.86 even under a 1 Pa load). An open item (docs/theory.md); 0.5 keeps clear of it
// and gives the 0.5 % requirement a margin of 2.5.
//
// The period is measured from the history itself: with a constant pressure after the ramp, the
// power f_ext . v is p0 times the rate of the swept volume, so external_work / (p0 A) is the
// mean displacement of the loaded face; its successive maxima are one period apart.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "app/simulation.hpp"
#include "tests/support/record.hpp"

namespace {

constexpr double kSize = 0.01, kP0 = 0.1e6, kRamp = 0.05e-3, kEnd = 7.5e-3;

grip::Json vibration_scene(const std::string& formulation) {
  grip::Json s;
  s["title"] = "undamped vibration of a loaded neo-Hookean block";
  s["mesh"] = {{"generator", "box"}, {"size", {kSize, kSize, kSize}}, {"cells", {4, 4, 4}}};
  s["material"] = {
      {"model", "neo_hookean"}, {"density", 1100.0}, {"C10", 0.5e6}, {"bulk_modulus", 50e6}};
  s["element"] = {{"formulation", formulation},
                  {"bulk_viscosity_linear", 0.0},
                  {"bulk_viscosity_quadratic", 0.0}};
  if (formulation == "reduced") s["element"]["hourglass_stiffness"] = 0.03;
  s["damping"] = {{"mass_proportional", 0.0}};
  s["constraints"]["base"] = {
      {"nodes", "bottom"}, {"type", "displacement"}, {"component", "all"}, {"value", 0.0}};
  s["loads"]["push"] = {{"surface", "top"},
                        {"type", "pressure"},
                        {"value", kP0},
                        {"amplitude", {{"type", "smooth_step"}, {"start", 0.0}, {"end", kRamp}}}};
  s["time"] = {{"end", kEnd}, {"dt_safety", 0.5}};
  s["output"] = {{"history_interval", 0.0}};  // end/1000 = 7.5 us, about every step
  return s;
}

void check_free_vibration(const std::string& formulation, const std::string& label) {
  grip::RunOptions o;
  o.write_files = false;
  const grip::RunResult res = grip::run_scene(grip::resolve_scene(vibration_scene(formulation)), o);
  const int it = res.column("time"), iW = res.column("external_work"),
            iE = res.column("energy_error"), iK = res.column("kinetic_energy"),
            iU = res.column("internal_energy"), iD = res.column("viscous_dissipation"),
            iS = res.column("step");

  // maxima of the mean displacement of the loaded face (W = p0 A u_mean after the ramp)
  const double A = kSize * kSize;
  std::vector<double> tmax;
  for (size_t k = 1; k + 1 < res.history.size(); ++k) {
    const auto &a = res.history[k - 1], &b = res.history[k], &c = res.history[k + 1];
    if (b[it] > kRamp && b[iW] > a[iW] && b[iW] >= c[iW]) tmax.push_back(b[it]);
  }
  ASSERT_GE(tmax.size(), 3u);
  const double period = (tmax.back() - tmax.front()) / (tmax.size() - 1);
  double umax = 0, umin = 1e300;
  for (const auto& r : res.history)
    if (r[it] > kRamp) {
      umax = std::max(umax, r[iW] / (kP0 * A));
      umin = std::min(umin, r[iW] / (kP0 * A));
    }
  const double periods = res.history.back()[it] / period;
  std::printf(
      "  %d steps, dt %.4g s; %zu maxima of the face displacement, period %.4g ms -> "
      "%.1f periods; face displacement between %.4g and %.4g mm\n",
      res.steps, res.dt_initial, tmax.size(), 1e3 * period, periods, 1e3 * umin, 1e3 * umax);
  EXPECT_GE(periods, 9.5);             // the run covers ~10 periods
  EXPECT_GT(umax - umin, 0.5 * umax);  // and it is a real vibration, not a creep to a rest state

  // undamped: no viscous dissipation at all
  for (const auto& r : res.history) ASSERT_EQ(r[iD], 0.0);

  // Energy balance. The library's max_energy_error (and its watchdog) count from step 100 on:
  // before, the ratio's denominator max(KE, IE, |W|) is still tiny and the ratio is not a
  // measure of the integration (documented in simulation.cpp; here 0.6 % at step 10, just
  // after the ramp, 0.29 % at step 12 and below 0.1 % from step 16 to 99). Step 100 is
  // t = 0.58 ms, before the first maximum; the check covers the following 9.4 periods.
  // The history's energy_error divides by the largest energy so far (Abaqus' measure); the
  // requirement is checked with the stricter instantaneous scale max(KE, IE, |W|) of the row
  // too, which is small where the block turns back (measured 0.13 % / 0.50 % / 0.23 % for
  // reduced / assumed_strain / one_point_fbar against 0.016-0.018 % with the running scale).
  double err_max = 0, t_worst = 0, inst_max = 0;
  const double E0 = res.history.front()[iK] + res.history.front()[iU] + res.history.front()[iD] -
                    res.history.front()[iW];
  for (const auto& r : res.history) {
    if (r[iS] < 100) continue;
    if (r[iE] > err_max) err_max = r[iE], t_worst = r[it];
    const double E = r[iK] + r[iU] + r[iD] - r[iW];
    const double scale = std::max({r[iK], r[iU], std::abs(r[iW])});
    if (scale > 0) inst_max = std::max(inst_max, std::abs(E - E0) / scale);
  }
  EXPECT_LE(err_max, inst_max * (1 + 1e-12));  // the running scale is never the smaller
  EXPECT_LT(inst_max, 5e-3);
  const auto& last = res.history.back();
  std::printf(
      "  final KE %.4g J, IE %.4g J, W %.4g J; max energy_error %.3g at t = %.4g ms "
      "(run's max_energy_error %.3g); against the row's own scale %.3g\n",
      last[iK], last[iU], last[iW], err_max, 1e3 * t_worst, res.max_energy_error, inst_max);
  EXPECT_LT(err_max, 5e-3);
  EXPECT_LT(res.max_energy_error, 5e-3);
  const std::string fv = "free vibration of a neo-Hookean block, no damping" + label;
  grip::test::record(fv, "max energy error from step 100", err_max, 5e-3)
      .note("dt_safety 0.5; O(dt^2) in the high modes; the largest energy so far as the scale");
  grip::test::record(fv, "the same against the row's own max(KE, IE, |W|)", inst_max, 5e-3);
  grip::test::record(fv, "periods covered", periods, 9.5).check("ge");
  // the kinetic energy is a large share of the total at some time after the ramp
  double kmax = 0;
  for (const auto& r : res.history)
    if (r[it] > kRamp) kmax = std::max(kmax, r[iK]);
  EXPECT_GT(kmax, 0.2 * last[iW]);
  if (formulation == "assumed_strain" || formulation == "one_point_fbar") {
    // the stabilisation is engaged: its energy is reported and not negligible
    double hg_max = 0;
    const int iH = res.column("hourglass_energy");
    for (const auto& r : res.history) hg_max = std::max(hg_max, r[iH] / std::max(r[iU], 1e-300));
    std::printf("  largest hourglass / internal energy %.3g\n", hg_max);
    EXPECT_GT(hg_max, 1e-3);
    grip::test::record(fv, "largest hourglass / internal energy", hg_max, NAN).info();
  }
}

TEST(EnergyFreeVibration, UndampedLoadedBlockConservesEnergy) {
  check_free_vibration("reduced", "");
}

// The same block with the assumed-strain element: its stabilisation uses the current shear
// modulus of the element (an energy that is not exactly a potential) and the co-rotation R of
// the element (held fixed in the force), so the energy balance checks both; same 0.5 %.
TEST(EnergyFreeVibration, AssumedStrainBlockConservesEnergy) {
  check_free_vibration("assumed_strain", ", assumed_strain");
}

// The same block with one_point_fbar: the co-rotational stabilisation of assumed_strain with the
// mean-dilatation element's hourglass energy; same 0.5 %.
TEST(EnergyFreeVibration, OnePointFbarBlockConservesEnergy) {
  check_free_vibration("one_point_fbar", ", one_point_fbar");
}

}  // namespace
