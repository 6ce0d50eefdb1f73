// Requirements: frictional heating of a sliding block through the
// staggered coupling to CVODE. A thin block (20 x 20 x 1 mm, linear elastic, nu = 0) under a
// rigid plate slides on the road at 0.5 m/s at uniform pressure p = 0.3 MPa, so that every
// bottom node gets the same flux and the surface temperature is that of a semi-infinite body
// (kappa t << depth^2) heated by a uniform flux:
//   (c) with constant mu: the mean contact temperature against the Duhamel integral of the
//       run's own mean flux (q_i = beta dD_i / (dt_i A), D the frictional dissipation);
//   (d) with mu(T) (wlf_savkoor): against the Volterra reference
//       T(t) = T0 + beta p / (e sqrt(pi)) int_0^t v(s) mu(T(s), v(s)) (t - s)^(-1/2) ds,
//       solved by product integration on a fine grid;
//   (e) the error of (d) against the coupling interval, with its measured order;
// plus the energy closure: dissipation = heat stored + heat to road + losses.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "app/simulation.hpp"
#include "tests/support/record.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;
// Young modulus of the block: 30 MPa, so that the block sticks for only ~0.02 ms (shear
// mu p h / G = 10 um at 0.5 m/s) before it slides; the references assume sliding at once
constexpr double kYoung = 3.0e7;
constexpr double kK = 0.25, kRho = 1100.0, kC = 1900.0;  // rubber (the schema's defaults)
constexpr double kT0 = 293.15, kV = 0.5, kP = 0.3e6, kArea = 4e-4;
const double kE = std::sqrt(kK * kRho * kC);  // effusivity, 719.0
const double kBeta = kE / (kE + 1500.0);      // effusivity partition, road 1500

grip::Json scene(const std::string& friction, double interval, const std::string& solver) {
  return grip::Json::parse(R"({
    "mesh": {"size": [0.02, 0.02, 0.001], "cells": [4, 4, 1]},
    "material": {"model": "linear_elastic", "E": )" +
                           std::to_string(kYoung) + R"(, "nu": 0.0, "density": 1100.0},
    "damping": {"mass_proportional": 5000.0},
    "constraints": {"top_plate": {"nodes": "top", "type": "rigid_plate", "force": [0, 0, -120.0],
        "fixed": ["x", "y"], "amplitude": {"type": "smooth_step", "start": 0.0, "end": 0.001}}},
    "rigid_surfaces": {"road": {"type": "plane", "velocity": [0.5, 0, 0],
        "amplitude": {"type": "smooth_step", "start": 0.001, "end": 0.0015}}},
    "contact": {"slave": ["bottom"], "master": "road", "friction": )" +
                           friction + R"(},
    "thermal": {"enabled": true, "columns": {"cells": 40, "depth": 0.001, "grading": 1.1},
                "coupling_interval": )" +
                           std::to_string(interval) + R"(,
                "cvode": {"linear_solver": ")" +
                           solver + R"("}},
    "time": {"end": 0.02},
    "output": {"history_interval": )" +
                           std::to_string(interval) + R"(}
  })");
}

grip::RunResult run(const grip::Json& s) {
  grip::RunOptions o;
  o.write_files = false;
  return grip::run_scene(grip::resolve_scene(s), o);
}

// the road's amplitude: grip's smooth_step, Abaqus' quintic 10 x^3 - 15 x^4 + 6 x^5 on [a, b]
double smooth_step(double t, double a, double b) {
  if (t <= a) return 0.0;
  if (t >= b) return 1.0;
  const double x = (t - a) / (b - a);
  return x * x * x * (10 - 15 * x + 6 * x * x);
}

// WLF-Savkoor factor of contact/friction_law.hpp with the parameters of the scene below
struct Savkoor {
  double f_min = 0.3, h = 1.0, v_m = 5.0, C1 = 8.86, C2 = 101.6, T_ref = kT0;
  double operator()(double v, double T) const {
    const double la = -C1 * (T - T_ref) / (C2 + T - T_ref);
    const double l = std::log10(std::max(v, 1e-6) * std::pow(10.0, la) / v_m);
    return f_min + (1 - f_min) * std::exp(-h * h * l * l);
  }
};
const char* kWlf = R"({"mu0": 1.0, "k": 0.0, "p_ref": 0.3e6,
    "rate_temperature": {"model": "wlf_savkoor", "f_min": 0.3, "h": 1.0, "v_m": 5.0,
                         "v_eps": 1e-6, "C1": 8.86, "C2": 101.6, "T_ref": 293.15}})";

// Volterra reference on [0, t_end] by product integration: q piecewise constant on cells of
// size h, evaluated at the cell's start (first order in h; h = 1 us makes it 1e-4 of the rise)
std::vector<double> volterra(double t_end, double h, std::vector<double>& times) {
  const Savkoor f;
  const int n = static_cast<int>(std::lround(t_end / h));
  std::vector<double> T(n + 1, kT0), q(n, 0.0);
  times.resize(n + 1);
  const double c = 2.0 / (kE * std::sqrt(kPi));
  for (int j = 0; j <= n; ++j) {
    const double t = j * h;
    times[j] = t;
    double s = 0;
    for (int i = 0; i < j; ++i) s += q[i] * (std::sqrt(t - i * h) - std::sqrt(t - (i + 1) * h));
    T[j] = kT0 + c * s;
    if (j < n) {
      const double v = kV * smooth_step(t, 0.001, 0.0015);
      q[j] = kBeta * kP * v * f(v, T[j]);
    }
  }
  return T;
}

double interp(const std::vector<double>& x, const std::vector<double>& y, double t) {
  const double h = x[1] - x[0];
  const size_t i = std::min(x.size() - 2, size_t(t / h));
  const double w = (t - x[i]) / h;
  return (1 - w) * y[i] + w * y[i + 1];
}

}  // namespace

TEST(ThermalCoupling, SlidingBlockMatchesDuhamelOfItsOwnFlux) {
  // klu (the default) and columns (Newton with the column blocks only): the same bounds
  for (const std::string solver : {"klu", "columns"}) {
    const grip::RunResult r =
        run(scene(R"({"mu0": 0.5, "k": 0.0, "p_ref": 0.3e6})", 1e-4, solver.c_str()));
    const int ct = r.column("time"), cd = r.column("frictional_dissipation"),
              cT = r.column("mean_contact_temperature");
    // q_i on [t_{i-1}, t_i] from the dissipation at the history rows (which are the sync times)
    std::vector<double> t, q;
    for (size_t j = 1; j < r.history.size(); ++j) {
      const double dt = r.history[j][ct] - r.history[j - 1][ct];
      if (dt <= 0) continue;
      t.push_back(r.history[j][ct]);
      q.push_back(kBeta * (r.history[j][cd] - r.history[j - 1][cd]) / (dt * kArea));
    }
    // Budget: the 40-cell column (first cell 2.3 um, 1.1 grading) resolves the diffusion length
    // sqrt(kappa t) = 17-35 um of t = 2.5-10 ms with a second-order surface value: error ~ (dz/l)^2
    // < 1e-2 at the first flux jumps, decaying after; rtol 1e-6; depth 1 mm >> 35 um. 1% of the
    // temperature rise.
    double worst = 0;
    for (size_t j = 0; j < t.size(); ++j) {
      if (t[j] < 0.005) continue;
      double s = 0;
      for (size_t i = 0; i <= j; ++i) {
        const double a = i == 0 ? t[0] - 1e-4 : t[i - 1];
        s += q[i] * (std::sqrt(t[j] - a) - std::sqrt(t[j] - t[i]));
      }
      const double dT_ref = 2.0 / (kE * std::sqrt(kPi)) * s;
      // history row j+1 is time t[j]
      const double dT = r.history[j + 1][cT] - kT0;
      worst = std::max(worst, std::abs(dT - dT_ref) / dT_ref);
    }
    std::printf(
        "%s, constant mu: mean contact temperature vs Duhamel of the run's flux: worst %.3e\n",
        solver.c_str(), worst);
    EXPECT_LT(worst, 1e-2);
    const std::string c1_name =
        "thermal coupling, thin block sliding at 0.5 m/s, constant mu = 0.5" +
        (solver == "klu" ? std::string() : ", linear solver " + solver);
    const char* c1 = c1_name.c_str();
    grip::test::record(c1, "mean contact temperature vs Duhamel of the run's flux (t > 5 ms)",
                       worst, 1e-2)
        .note("column discretisation (dz/l)^2 below 1e-2, rtol 1e-6");
    // energy closure (linear multistep methods conserve the discrete energy, a linear invariant,
    // to the Newton tolerance): 1e-6 is far above round-off, far below any bookkeeping error
    const double D = r.final_value("frictional_dissipation");
    const double closure = (D - r.final_value("heat_into_body") - r.final_value("heat_to_road") -
                            r.final_value("heat_losses")) /
                           D;
    std::printf("energy closure: %.3e of %.4f J\n", closure, D);
    EXPECT_LT(std::abs(closure), 1e-6);
    EXPECT_NEAR(r.final_value("heat_to_road") / D, 1 - kBeta, 1e-12);
    grip::test::record(c1, "energy closure (dissipation - stored - road - losses) / dissipation",
                       std::abs(closure), 1e-6);
    grip::test::record(c1, "road share of the heat", r.final_value("heat_to_road") / D, 1e-12)
        .reference(1 - kBeta)
        .note("effusivity partition 1 - beta");
  }
}

TEST(ThermalCoupling, TemperatureDependentFrictionMatchesVolterraAndConvergesInTheInterval) {
  std::vector<double> tv;
  const std::vector<double> Tv = volterra(0.02, 1e-6, tv);
  const double rise = Tv.back() - kT0;
  std::printf("Volterra reference: T(20 ms) - T0 = %.4f K, mu from %.4f to %.4f\n", rise,
              Savkoor()(kV, kT0), Savkoor()(kV, Tv.back()));
  const double intervals[] = {4e-4, 2e-4, 1e-4, 5e-5};
  std::vector<double> err, final_T;
  for (double dc : intervals) {
    const grip::RunResult r = run(scene(kWlf, dc, "spgmr"));
    const int ct = r.column("time"), cT = r.column("mean_contact_temperature");
    double worst = 0;
    for (const auto& row : r.history) {
      if (row[ct] < 0.005) continue;
      const double ref = interp(tv, Tv, row[ct]) - kT0;
      worst = std::max(worst, std::abs(row[cT] - kT0 - ref) / ref);
    }
    err.push_back(worst);
    final_T.push_back(r.final_value("mean_contact_temperature"));
    grip::test::record("thermal coupling, mu(T) wlf_savkoor",
                       "T - T0 vs Volterra reference, worst relative over t > 5 ms", worst,
                       dc == 1e-4 ? 2e-2 : NAN)
        .check(dc == 1e-4 ? "le" : "info")
        .level("coupling interval", dc)
        .note("2 % required at the default interval 1e-4 s");
    std::printf(
        "coupling interval %.1e s: worst relative error of T - T0 over t > 5 ms %.3e, "
        "T(20 ms) - T0 = %.5f K (reference %.5f K)\n",
        dc, worst, final_T.back() - kT0, rise);
  }
  // (d) within 2% at the scene's default interval 1e-4 s (the required bound). Budget: the
  // one-interval lag of T in mu (below 1e-3, see (e)), the ~0.02 ms the block sticks before
  // it slides (the reference slides at once: 0.5 x 0.02/19 = 5e-4 of the rise), the column's
  // discretisation (6e-4 in the constant-mu test).
  EXPECT_LT(err[2], 2e-2);
  // (e) The reference has its own offset (the stick phase), so the order comes from the
  // successive differences of T(20 ms) as the interval halves: the lag of T in mu is first
  // order in the interval (T of the previous sync), so each difference halves: order 1. The
  // band [0.8, 1.3] allows the second-order remainder at the coarsest interval.
  const double o1 = std::log2((final_T[0] - final_T[1]) / (final_T[1] - final_T[2]));
  const double o2 = std::log2((final_T[1] - final_T[2]) / (final_T[2] - final_T[3]));
  std::printf("observed order of the coupling error: %.2f (4e-4..1e-4 s), %.2f (2e-4..5e-5 s)\n",
              o1, o2);
  EXPECT_GT(o1, 0.8);
  EXPECT_LT(o1, 1.3);
  EXPECT_GT(o2, 0.8);
  EXPECT_LT(o2, 1.3);
  for (int i = 0; i < 3; ++i)
    grip::test::record("thermal coupling, mu(T) wlf_savkoor",
                       "|T(20 ms) difference| as the interval halves",
                       std::abs(final_T[i] - final_T[i + 1]), NAN)
        .info()
        .level("coupling interval", intervals[i + 1])
        .unit("K");
  grip::test::record("thermal coupling, mu(T) wlf_savkoor", "order in the interval, 4e-4..1e-4 s",
                     o1, 0.8)
      .upper(1.3)
      .order(o1)
      .note("first order: T of the previous sync in mu");
  grip::test::record("thermal coupling, mu(T) wlf_savkoor", "order in the interval, 2e-4..5e-5 s",
                     o2, 0.8)
      .upper(1.3)
      .order(o2);
}
