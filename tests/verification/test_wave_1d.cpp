// One-dimensional elastic wave in a bar (linear_elastic, nu = 0 so that there is no lateral
// coupling: every cross-section moves as a plane and the bar is a 1-D continuum with wave speed
// c = sqrt(E / rho) = sqrt(1e7 / 1000) = 100 m/s).
//
// Bar along z: length L = 0.1 m, cross-section A = 0.01 x 0.01 m^2, 100 cells (h = 1 mm). The
// end z = 0 (`bottom`) is driven at constant velocity v0 = 0.01 m/s in z from t = 0; the rest
// is free. Exact solution (d'Alembert, characteristics):
//   0 < t < 2L/c: a compression front (sigma = -rho c v0) runs to the free end (reached at
//     L/c), reflects as a relief wave (sigma back to 0, particle velocity 2 v0), which returns
//     to the driven end at t = 2L/c. Meanwhile the driving force is R = rho c A v0 = 0.1 N,
//     constant, and the work done is W = rho c A v0^2 t (input power 1e-3 W).
//   t > 2L/c: the driven end must slow the material from 2 v0 to v0: a tension wave leaves it,
//     sigma = +rho c v0, so the reaction jumps from +rho c A v0 to -rho c A v0.
// Measured: (a) mean reaction on the plateau and the external work against rho c A v0 (t),
// (b) the return time 2L/c of the reflected front, taken as the time where the reaction crosses
// zero (the midpoint of its jump +R -> -R): the midpoint of a front, smeared by bulk viscosity
// and mesh dispersion, travels at c, so this is a robust measure of the arrival.
// Bulk viscosity is left at its defaults (b1 = 0.06, b2 = 1.2).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "app/simulation.hpp"
#include "tests/support/record.hpp"

namespace {

constexpr double kE = 1e7, kRho = 1000.0, kL = 0.1, kW = 0.01, kV0 = 0.01;
constexpr int kCells = 100;

grip::Json wave_scene() {
  grip::Json s;
  s["title"] = "1-D wave in a bar";
  s["mesh"] = {{"generator", "box"}, {"size", {kW, kW, kL}}, {"cells", {1, 1, kCells}}};
  s["material"] = {{"model", "linear_elastic"}, {"density", kRho}, {"E", kE}, {"nu", 0.0}};
  s["element"] = {{"formulation", "reduced"}};
  s["constraints"]["drive"] = {
      {"nodes", "bottom"}, {"type", "velocity"}, {"component", "z"}, {"value", kV0}};
  const double c = std::sqrt(kE / kRho);
  s["time"] = {{"end", 2.5 * kL / c}};
  return s;
}

TEST(Wave1D, DrivenEndForceAndReflectionTime) {
  const double c = std::sqrt(kE / kRho);  // 100 m/s
  const double A = kW * kW;
  const double R0 = kRho * c * A * kV0;  // 0.1 N
  const double T = kL / c;               // 1 ms

  grip::RunOptions o;
  o.write_files = false;
  const grip::RunResult res = grip::run_scene(grip::resolve_scene(wave_scene()), o);
  const int it = res.column("time"), iR = res.column("reaction_drive_z"),
            iW = res.column("external_work"), iK = res.column("kinetic_energy"),
            iU = res.column("internal_energy"), iD = res.column("viscous_dissipation");
  ASSERT_GT(res.history.size(), 100u);
  std::printf("  %d steps, dt %.4g s (h/c = %.4g s)\n", res.steps, res.dt_initial, 1e-3 / c);

  // (a) plateau: mean reaction over 0.2 T < t < 1.8 T (away from the start transient and the
  // return of the reflected front, whose smeared width is a few cells = a few 0.01 T). 2 %
  // tolerance: the plateau of the discrete solution carries the Gibbs ripple of the front
  // (mesh dispersion) damped by the linear bulk viscosity; its mean is the exact Rankine-
  // Hugoniot value rho c v0 (viscous stress vanishes where the strain rate does), so 2 % is
  // the allowance for the ripple and the finite averaging window.
  double sum = 0, rmin = 1e300, rmax = -1e300;
  int n = 0;
  for (const auto& row : res.history)
    if (row[it] > 0.2 * T && row[it] < 1.8 * T) {
      sum += row[iR];
      rmin = std::min(rmin, row[iR]);
      rmax = std::max(rmax, row[iR]);
      ++n;
    }
  ASSERT_GT(n, 50);
  const double Rmean = sum / n;
  std::printf("  plateau reaction: mean %.6g N (exact %.6g N, %+.3f %%), range [%.6g, %.6g] N\n",
              Rmean, R0, 100 * (Rmean / R0 - 1), rmin, rmax);
  EXPECT_NEAR(Rmean, R0, 0.02 * R0);
  const char* wave = "1-D wave in a bar, 100 cells, c = 100 m/s";
  grip::test::record(wave, "plateau reaction / (rho c A v0) - 1", Rmean / R0 - 1, 0.02)
      .note("Gibbs ripple of the front damped by bulk viscosity; mean is Rankine-Hugoniot");
  // input power R v0 (a required quantity): same relative error as R
  EXPECT_NEAR(Rmean * kV0, R0 * kV0, 0.02 * R0 * kV0);

  // external work at t = 1.8 T against rho c A v0^2 t (2 %, same reasoning: the integral of
  // the reaction, start transient included)
  double W18 = 0, t18 = 0;
  for (const auto& row : res.history)
    if (row[it] <= 1.8 * T) W18 = row[iW], t18 = row[it];
  const double Wex = R0 * kV0 * t18;
  std::printf("  external work at t = %.4g s: %.6g J (exact %.6g J, %+.3f %%)\n", t18, W18, Wex,
              100 * (W18 / Wex - 1));
  EXPECT_NEAR(W18, Wex, 0.02 * Wex);
  grip::test::record(wave, "external work at 1.8 L/c / (rho c A v0^2 t) - 1", W18 / Wex - 1, 0.02);

  // (b) the reaction crosses zero when the reflected front is back: first sign change after
  // 1.5 T, linearly interpolated between the two history rows around it.
  double t_cross = -1;
  for (size_t k = 1; k < res.history.size(); ++k) {
    const auto& a = res.history[k - 1];
    const auto& b = res.history[k];
    if (a[it] > 1.5 * T && a[iR] > 0 && b[iR] <= 0) {
      t_cross = a[it] + (b[it] - a[it]) * a[iR] / (a[iR] - b[iR]);
      break;
    }
  }
  ASSERT_GT(t_cross, 0) << "the reaction never changed sign after 1.5 L/c";
  std::printf("  reflected front back at the driven end: t = %.6g s (2L/c = %.6g s, %+.3f %%)\n",
              t_cross, 2 * T, 100 * (t_cross / (2 * T) - 1));
  // 2 % of 2L/c = 40 us = 4 cells of travel: the front midpoint is located to about a cell
  // (history every step, dt ~ 0.85 h/c), far inside the tolerance; a wrong wave speed (mass or
  // stiffness error) of more than 2 % would fail.
  EXPECT_NEAR(t_cross, 2 * T, 0.02 * 2 * T);
  grip::test::record(wave, "return time of the reflected front / (2L/c) - 1", t_cross / (2 * T) - 1,
                     0.02)
      .note("2 % of 2L/c = 4 cells of travel");

  // after the return: tension, R -> -rho c A v0 (mean over 2.2 T < t < 2.5 T; 5 %: a shorter
  // window right behind a front, where the ripple is largest)
  double s2 = 0;
  int n2 = 0;
  for (const auto& row : res.history)
    if (row[it] > 2.2 * T) s2 += row[iR], ++n2;
  ASSERT_GT(n2, 10);
  std::printf("  reaction after the return: mean %.6g N (exact %.6g N)\n", s2 / n2, -R0);
  EXPECT_NEAR(s2 / n2, -R0, 0.05 * R0);
  grip::test::record(wave, "reaction after the return / (-rho c A v0) - 1", s2 / n2 / -R0 - 1,
                     0.05);

  // energy balance of the run (the history's own check): KE + IE + D - W stays at zero
  const auto& last = res.history.back();
  std::printf("  final: KE %.4g J, IE %.4g J, D_visc %.4g J, W %.4g J, max energy error %.3g\n",
              last[iK], last[iU], last[iD], last[iW], res.max_energy_error);
  EXPECT_LT(res.max_energy_error, 1e-2);
  grip::test::record(wave, "max energy error", res.max_energy_error, 1e-2);
}

}  // namespace
