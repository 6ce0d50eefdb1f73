// Requirement: the `columns` model against analytic heat
// conduction — semi-infinite body under constant and switched-off flux, the insulated slab
// (series solution) with the measured spatial order, 2-D lateral spreading of a Gaussian with
// its measured order, and a stiff column (first cell 1e-9 m) integrated by BDF in few steps.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

#include "tests/support/record.hpp"
#include "thermal/thermal.hpp"

namespace {

using grip::thermal::SurfaceHeat;
using grip::thermal::SurfaceTopology;
using grip::thermal::ThermalSettings;

// rubber (the scene.thermal defaults): kappa = k / (rho c) = 1.196e-7 m^2/s
constexpr double k = 0.25, rho = 1100, c = 1900, kappa = k / (rho * c);

// nx x ny nodes on a flat patch of spacing h starting at (x0, x0), quads counter-clockwise.
SurfaceTopology patch(int nx, int ny, double h, double x0 = 0) {
  SurfaceTopology s;
  s.n_local = s.n_owned = nx * ny;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) s.x.insert(s.x.end(), {x0 + i * h, x0 + j * h, 0.0});
  for (int j = 0; j + 1 < ny; ++j)
    for (int i = 0; i + 1 < nx; ++i) {
      const int a = i + nx * j;
      s.quads.insert(s.quads.end(), {a, a + 1, a + 1 + nx, a + nx});
    }
  return s;
}

void uniform_flux(SurfaceHeat& heat, double q) {
  std::vector<double> qn(heat.num_owned(), q);
  std::vector<unsigned char> contact(heat.num_owned(), 1);
  heat.set_forcing(qn.data(), contact.data());
}

// T_s - T0 of a semi-infinite body under flux q from t = 0 [Carslaw & Jaeger 2.9 (7)]
double semi_infinite(double q, double t) {
  return 2 * q * std::sqrt(kappa * t / M_PI) / k;
}

ThermalSettings column_settings(int cells, double depth, double grading) {
  ThermalSettings t;
  t.k = k, t.rho = rho, t.c = c;
  t.cells = cells, t.depth = depth, t.grading = grading;
  t.rtol = 1e-9, t.atol = 1e-9;
  return t;
}

TEST(ThermalColumns, SemiInfiniteConstantFluxAndSwitchOff) {
  // 4 x 4 patch, uniform q (lateral conduction inactive), depth 1 mm >> sqrt(kappa t) = 35 um
  // at 10 ms: the insulated bottom changes T_s by erfc-terms ~ exp(-D^2/(kappa t)) = 0.
  // Geometric grading: the error is second order in (g - 1) (asserted below, from g = 1.1 and
  // 1.05); its constant is ~0.13 (relative error / (g-1)^2), so with g = 1.05 the relative
  // error is <= 3.3e-4 and we assert 1e-3. CVODE at rtol 1e-9 adds < 1e-6.
  const double q = 1e5;
  std::vector<double> err[2];
  const double gradings[2] = {1.1, 1.05};
  const int cells[2] = {60, 120};  // both reach 1 mm with a first cell of 3.3e-7 / 1.4e-7 m
  for (int m = 0; m < 2; ++m) {
    SurfaceHeat heat(column_settings(cells[m], 1e-3, gradings[m]), patch(4, 4, 1e-3));
    uniform_flux(heat, q);
    for (double t : {1e-4, 1e-3, 1e-2}) {
      heat.advance_to(t);
      const double rise = heat.surface_temperature()[5] - 293.15;
      err[m].push_back(std::abs(rise / semi_infinite(q, t) - 1));
      char quantity[64];
      std::snprintf(quantity, sizeof quantity, "relative error of T_s at t = %.0e s", t);
      grip::test::record("semi-infinite body, constant flux 1e5 W/m^2", quantity, err[m].back(),
                         m == 1 ? 1e-3 : NAN)
          .level("g - 1", gradings[m] - 1)
          .check(m == 1 ? "le" : "info")
          .note("reference 2q sqrt(kappa t/pi)/k [Carslaw & Jaeger 2.9]; error ~0.13 (g-1)^2");
      std::printf("g %.2f cells %3d t %.0e: T_s - T0 = %.6f K, exact %.6f K, rel. error %.2e\n",
                  gradings[m], cells[m], t, rise, semi_infinite(q, t), err[m].back());
      for (int n = 0; n < 16; ++n)  // uniform: every node the same to round-off
        EXPECT_NEAR(heat.surface_temperature()[n], heat.surface_temperature()[5], 1e-9);
    }
  }
  for (std::size_t i = 0; i < err[1].size(); ++i) {
    EXPECT_LT(err[1][i], 1e-3);
    const double rate = std::log(err[0][i] / err[1][i]) / std::log(0.1 / 0.05);
    std::printf("order in (g - 1): %.2f\n", rate);
    EXPECT_GT(rate, 2 - 0.1);
    const double times[3] = {1e-4, 1e-3, 1e-2};
    char quantity[64];
    std::snprintf(quantity, sizeof quantity, "order in (g - 1) at t = %.0e s", times[i]);
    grip::test::record("semi-infinite body, constant flux 1e5 W/m^2", quantity, rate, 2 - 0.1)
        .check("ge")
        .order(rate);
  }

  // Switch-off at t0 = 2 ms: superposition of +q from 0 and -q from t0,
  // T_s - T0 = (2q/k) sqrt(kappa/pi) (sqrt t - sqrt(t - t0)); same grid and bound (1e-3 of the
  // peak rise: after switch-off the rise decays, so the error is measured against the peak).
  SurfaceHeat heat(column_settings(120, 1e-3, 1.05), patch(4, 4, 1e-3));
  const double t0 = 2e-3;
  uniform_flux(heat, q);
  heat.advance_to(t0);
  const double peak = semi_infinite(q, t0);
  uniform_flux(heat, 0.0);
  for (double t : {2.5e-3, 4e-3, 8e-3}) {
    heat.advance_to(t);
    const double exact = 2 * q / k * std::sqrt(kappa / M_PI) * (std::sqrt(t) - std::sqrt(t - t0));
    const double rise = heat.surface_temperature()[5] - 293.15;
    std::printf("switch-off t %.1e: T_s - T0 = %.6f K, exact %.6f K, error / peak %.2e\n", t, rise,
                exact, std::abs(rise - exact) / peak);
    EXPECT_NEAR(rise, exact, 1e-3 * peak);
    char quantity[64];
    std::snprintf(quantity, sizeof quantity, "error / peak rise at t = %.1e s", t);
    grip::test::record("semi-infinite body, flux switched off at 2 ms", quantity,
                       std::abs(rise - exact) / peak, 1e-3)
        .note("superposition (2q/k) sqrt(kappa/pi) (sqrt t - sqrt(t - t0)); g = 1.05");
  }
}

double slab_series(double Fo) {  // T_s k/(q L) of an insulated slab [Carslaw & Jaeger 3.3]
  double s = 0;
  for (int n = 1; n < 200; ++n) s += std::exp(-n * n * M_PI * M_PI * Fo) / (n * n);
  return Fo + 1.0 / 3 - 2 / (M_PI * M_PI) * s;
}

TEST(ThermalColumns, InsulatedSlabAndSpatialOrder) {
  // The series, summed to 200 terms (remainder < exp(-200^2 pi^2 Fo) = 0), against reference
  // values to 6 digits: rounding, 5e-7.
  EXPECT_NEAR(slab_series(0.1), 0.356826, 5e-7);
  EXPECT_NEAR(slab_series(0.5), 0.831876, 5e-7);
  EXPECT_NEAR(slab_series(1.0), 1.333323, 5e-7);
  // Slab L = 1 mm = depth, uniform cells, q = k/L (T_s in units qL/k = 1 K), T0 = 0 so that
  // rtol = 1e-10 is relative to the rise: the time error (<~1e-8) is far below the spatial
  // error at 80 cells (~1e-5 at Fo = 0.1).
  const double L = 1e-3, Fo[3] = {0.1, 0.5, 1.0};
  const int cells[4] = {10, 20, 40, 80};
  double err[4][3];
  for (int m = 0; m < 4; ++m) {
    ThermalSettings t = column_settings(cells[m], L, 1.0);
    t.T0 = 0, t.T_air = 0, t.rtol = 1e-10, t.atol = 1e-12;
    SurfaceHeat heat(t, patch(2, 2, 1e-3));
    uniform_flux(heat, k / L);
    for (int i = 0; i < 3; ++i) {
      heat.advance_to(Fo[i] * L * L / kappa);
      err[m][i] = heat.surface_temperature()[0] - slab_series(Fo[i]);
    }
  }
  std::printf("cells   error(Fo=0.1)  order   error(Fo=0.5)  order   error(Fo=1)  order\n");
  for (int m = 0; m < 4; ++m) {
    std::printf("%5d", cells[m]);
    for (int i = 0; i < 3; ++i) {
      std::printf("   %11.3e", err[m][i]);
      if (m == 0) {
        std::printf("     - ");
        continue;
      }
      const double rate = std::log2(std::abs(err[m - 1][i] / err[m][i]));
      std::printf("  %5.2f", rate);
      EXPECT_GT(rate, 1.9) << "cells " << cells[m] << " Fo " << Fo[i];
      char quantity[64];
      std::snprintf(quantity, sizeof quantity, "order at Fo = %.1f, %d -> %d cells", Fo[i],
                    cells[m - 1], cells[m]);
      grip::test::record("insulated slab, uniform cells", quantity, rate, 1.9)
          .check("ge")
          .order(rate);
    }
    std::printf("\n");
  }
  // and the values themselves at 80 cells: second order with constant ~0.07 at Fo = 0.1 gives
  // 0.07 / 80^2 = 1.1e-5; asserted 2e-5 (and the same bound at later Fo, where it is smaller)
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(err[3][i], 0.0, 2e-5);
  for (int i = 0; i < 3; ++i)
    for (int m = 0; m < 4; ++m) {
      char quantity[64];
      std::snprintf(quantity, sizeof quantity, "|error of T_s| at Fo = %.1f (units qL/k)", Fo[i]);
      grip::test::record("insulated slab, uniform cells", quantity, std::abs(err[m][i]),
                         m == 3 ? 2e-5 : NAN)
          .check(m == 3 ? "le" : "info")
          .level("cells", cells[m])
          .note("series Fo + 1/3 - (2/pi^2) sum exp(-n^2 pi^2 Fo)/n^2 [Carslaw & Jaeger 3.3]");
    }
}

TEST(ThermalColumns, LateralSpreadingOfAGaussian) {
  // Initial T = T0 + A exp(-r^2 / (2 s0^2)), uniform in depth, no flux, insulated bottom:
  // every layer diffuses in the plane with kappa, T = T0 + A s0^2/s^2 exp(-r^2/(2 s^2)),
  // s^2 = s0^2 + 2 kappa t. s0 = 1 mm, t = s0^2/(2 kappa) (s^2 doubles), patch [-8, 8] mm:
  // 5.7 s at the end, the zero-flux edges change T by ~A exp(-16) = 1e-6 K. Error: max over
  // nodes, meshes h = 0.5 and 0.25 mm; the bilinear FE Laplacian with lumped area is second
  // order at the nodes of a uniform mesh: rate > 2 - 0.1. CVODE rtol 1e-9: time error ~1e-7 K.
  const double A = 10, s0 = 1e-3, half = 8e-3, t_end = s0 * s0 / (2 * kappa);
  double err[2];
  const int n_side[2] = {33, 65};
  for (int m = 0; m < 2; ++m) {
    const int n = n_side[m];
    const double h = 2 * half / (n - 1);
    ThermalSettings t = column_settings(2, 1e-3, 1.0);
    SurfaceHeat heat(t, patch(n, n, h, -half));
    std::vector<double> T(n * n), r2(n * n);
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const double x = -half + i * h, y = -half + j * h;
        r2[i + n * j] = x * x + y * y;
        T[i + n * j] = t.T0 + A * std::exp(-r2[i + n * j] / (2 * s0 * s0));
      }
    heat.set_temperature(T.data());
    uniform_flux(heat, 0.0);
    heat.advance_to(t_end);
    const double s2 = s0 * s0 + 2 * kappa * t_end;
    err[m] = 0;
    for (int p = 0; p < n * n; ++p) {
      const double exact = t.T0 + A * s0 * s0 / s2 * std::exp(-r2[p] / (2 * s2));
      err[m] = std::max(err[m], std::abs(heat.surface_temperature()[p] - exact));
      // uniform in depth stays uniform (no vertical gradient): both cells equal
      ASSERT_NEAR(heat.cell_temperature(p, 0), heat.cell_temperature(p, 1), 1e-6);
    }
    const auto st = heat.stats();
    std::printf("h = %.3f mm: max error %.3e K (peak rise %.3f K), steps %ld\n", h * 1e3, err[m],
                A * s0 * s0 / s2, st.steps);
    // the energy is conserved (no flux, no loss): stored heat constant to 1e-6 relative
    const auto e = heat.energy();
    EXPECT_NEAR(e.stored, e.stored_initial, 1e-6 * e.stored_initial);
    grip::test::record("lateral spreading of a Gaussian", "max nodal error", err[m], NAN)
        .info()
        .level("h", h)
        .unit("K")
        .note("exact A s0^2/s^2 exp(-r^2/(2 s^2)); peak rise 5 K");
    char quantity[64];
    std::snprintf(quantity, sizeof quantity, "stored heat change (relative), h = %.2f mm", h * 1e3);
    grip::test::record("lateral spreading of a Gaussian", quantity,
                       std::abs(e.stored / e.stored_initial - 1), 1e-6);
  }
  const double rate = std::log2(err[0] / err[1]);
  std::printf("lateral order: %.2f\n", rate);
  EXPECT_GT(rate, 2 - 0.1);
  EXPECT_LT(err[1], 0.01 * A);  // 1 % of the initial amplitude on the fine mesh
  grip::test::record("lateral spreading of a Gaussian", "order in h", rate, 2 - 0.1)
      .check("ge")
      .order(rate);
  grip::test::record("lateral spreading of a Gaussian", "max nodal error / A, h = 0.25 mm",
                     err[1] / A, 0.01);
}

double grading_for_first_cell(double dz0, double D, int N) {
  double lo = 1 + 1e-12, hi = 4;  // dz0(g) = D (g - 1)/(g^N - 1) decreases with g
  for (int i = 0; i < 200; ++i) {
    const double g = 0.5 * (lo + hi);
    (D * (g - 1) / (std::pow(g, N) - 1) > dz0 ? lo : hi) = g;
  }
  return 0.5 * (lo + hi);
}

TEST(ThermalColumns, StiffColumnWithBdf) {
  // 120 cells over 1 mm with a first cell of 1e-9 m (g = 1.10): the column's eigenvalues span
  // 4 kappa/dz0^2 = 5e11 1/s down to kappa (pi/2D)^2 = 0.3 1/s, a stiffness ratio of ~2e12.
  // Explicit Euler would need dt < rho c dz0^2/(2k) = 4.2e-12 s, i.e. 2.4e9 steps to 10 ms.
  // BDF's step follows the accuracy of the smooth solution (T_s ~ sqrt t): the step grows
  // geometrically from h0 ~ 1e-12 s, ~20 steps per decade of time at rtol 1e-6 over 10
  // decades -> a few hundred; asserted < 1000. Accuracy: the (g - 1)^2 law of the first test
  // gives 0.13 (0.10)^2 = 1.3e-3 relative; asserted 2e-3 (CVODE rtol 1e-6 adds ~1e-6).
  const int cells = 120;
  const double D = 1e-3, dz0 = 1e-9, q = 1e5;
  ThermalSettings t = column_settings(cells, D, grading_for_first_cell(dz0, D, cells));
  t.rtol = 1e-6, t.atol = 1e-8;
  const auto wall0 = std::chrono::steady_clock::now();
  SurfaceHeat heat(t, patch(2, 2, 1e-3));
  ASSERT_NEAR(heat.cell_sizes()[0], dz0, 1e-6 * dz0);
  uniform_flux(heat, q);
  for (double time : {1e-6, 1e-4, 1e-2}) {
    heat.advance_to(time);
    const double rise = heat.surface_temperature()[0] - t.T0;
    std::printf("t %.0e: T_s - T0 = %.6f K, exact %.6f K, rel. error %.2e\n", time, rise,
                semi_infinite(q, time), rise / semi_infinite(q, time) - 1);
    EXPECT_NEAR(rise / semi_infinite(q, time), 1.0, 2e-3);
    char quantity[64];
    std::snprintf(quantity, sizeof quantity, "relative error of T_s at t = %.0e s", time);
    grip::test::record("stiff column, dz_0 = 1e-9 m, 120 cells", quantity,
                       rise / semi_infinite(q, time) - 1, 2e-3)
        .note("semi-infinite reference; (g - 1)^2 law gives 1.3e-3");
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  const auto st = heat.stats();
  const double dt_explicit = rho * c * dz0 * dz0 / (2 * k);
  std::printf(
      "grading %.4f, stiffness ratio %.1e: BDF %ld steps, %ld RHS, %ld Jacobians, %.3f s "
      "wall; explicit Euler dt < %.2e s -> %.2e steps\n",
      t.grading, (4 * kappa / (dz0 * dz0)) / (kappa * std::pow(M_PI / (2 * D), 2)), st.steps,
      st.rhs_evals, st.jac_evals, wall, dt_explicit, 1e-2 / dt_explicit);
  EXPECT_LT(st.steps, 1000);
  const char* stiff = "stiff column, dz_0 = 1e-9 m, 120 cells";
  grip::test::record(stiff, "BDF steps to 10 ms", double(st.steps), 1000)
      .note("rtol 1e-6; the step follows the accuracy of the smooth solution");
  grip::test::record(stiff, "RHS evaluations", double(st.rhs_evals), NAN).info();
  grip::test::record(stiff, "Jacobian evaluations", double(st.jac_evals), NAN).info();
  grip::test::record(stiff, "CVODE wall time", wall, NAN).info().unit("s");
  grip::test::record(stiff, "stiffness ratio",
                     (4 * kappa / (dz0 * dz0)) / (kappa * std::pow(M_PI / (2 * D), 2)), NAN)
      .info();
  grip::test::record(stiff, "explicit Euler step bound rho c dz_0^2 / (2k)", dt_explicit, NAN)
      .info()
      .unit("s");
  grip::test::record(stiff, "explicit Euler steps to 10 ms", 1e-2 / dt_explicit, NAN).info();
}

}  // namespace
