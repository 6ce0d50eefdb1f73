// Requirement: the frictional heat of a node enters through its contact area, the same area
// that gives its pressure (pcam or nodal), so that with PCAM a coarse and a fine side mesh give
// the same contact temperatures, as they give the same pressures. A 30 x 15 x 8 mm block
// (neo-Hookean, F-bar) under 90 N slides at 1 m/s with mu = 0.5 and beta = 1, slave bottom and
// sides, 6 x 3 cells on the bottom and 2 (coarse) or 16 (fine side mesh) cells over the height.
//   - pcam: the mean contact temperature rise of the coarse and the fine side mesh within 4 %
//     of each other and of the semi-infinite (Duhamel) response to the run's own mean flux
//     over its contact area, q(t) = beta dD/dt / A_contact;
//   - nodal: the coarse mesh counts the side faces' area into its edge nodes, which dilutes
//     their flux: its rise is more than 10 % below the fine side mesh's (the dilution that the
//     contact area removes; a regression guard that nodal stays what it is);
//   - the heat balance closes (dissipation = stored + road + losses) to 1e-6.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "app/simulation.hpp"
#include "tests/support/record.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kK = 0.25, kRho = 1100.0, kC = 1900.0, kT0 = 293.15;

grip::RunResult run(const std::string& area, int nz) {
  const grip::Json s = grip::Json::parse(R"({
    "mesh": {"size": [0.030, 0.015, 0.008], "cells": [6, 3, )" +
                                         std::to_string(nz) + R"(]},
    "material": {"model": "neo_hookean", "C10": 0.5e6, "bulk_modulus": 50e6},
    "element": {"formulation": "fbar"},
    "damping": {"mass_proportional": 6000.0},
    "constraints": {"top_plate": {"nodes": "top", "type": "rigid_plate", "force": [0, 0, -90.0],
        "fixed": ["x", "y"], "amplitude": {"type": "smooth_step", "start": 0.0, "end": 0.002}}},
    "rigid_surfaces": {"road": {"type": "plane", "velocity": [1.0, 0, 0],
        "amplitude": {"type": "smooth_step", "start": 0.002, "end": 0.0025}}},
    "contact": {"slave": ["bottom", "sides"], "master": "road", "area": ")" +
                                         area + R"(", "friction": {"mu0": 0.5, "k": 0.0}},
    "thermal": {"enabled": true, "partition": {"type": "fixed", "beta": 1.0},
                "columns": {"cells": 30, "depth": 0.002, "grading": 1.15},
                "coupling_interval": 1e-4},
    "time": {"end": 0.01},
    "output": {"history_interval": 1e-4}
  })");
  grip::RunOptions o;
  o.write_files = false;
  return grip::run_scene(grip::resolve_scene(s), o);
}

// Duhamel: dT(t_j) = 2 / (e sqrt(pi)) sum_i q_i (sqrt(t_j - t_{i-1}) - sqrt(t_j - t_i)), with q_i
// the mean flux over the contact area on [t_{i-1}, t_i] (the history rows are the sync times)
double duhamel_worst(const grip::RunResult& r, double t_from) {
  const int ct = r.column("time"), cd = r.column("frictional_dissipation"),
            ca = r.column("contact_area"), cT = r.column("mean_contact_temperature");
  const double e = std::sqrt(kK * kRho * kC);
  std::vector<double> t = {0.0}, q = {0.0};
  std::vector<double> dT = {0.0};
  for (size_t j = 1; j < r.history.size(); ++j) {
    const double dt = r.history[j][ct] - r.history[j - 1][ct];
    if (dt <= 0) continue;
    const double A = r.history[j][ca];
    t.push_back(r.history[j][ct]);
    q.push_back(A > 0 ? (r.history[j][cd] - r.history[j - 1][cd]) / (dt * A) : 0.0);
    dT.push_back(r.history[j][cT] - kT0);
  }
  double worst = 0;
  for (size_t j = 1; j < t.size(); ++j) {
    if (t[j] < t_from) continue;
    double s = 0;
    for (size_t i = 1; i <= j; ++i)
      s += q[i] * (std::sqrt(t[j] - t[i - 1]) - std::sqrt(t[j] - t[i]));
    const double ref = 2.0 / (e * std::sqrt(kPi)) * s;
    worst = std::max(worst, std::abs(dT[j] - ref) / ref);
  }
  return worst;
}

double closure(const grip::RunResult& r) {
  const double D = r.final_value("frictional_dissipation");
  return (D - r.final_value("heat_into_body") - r.final_value("heat_to_road") -
          r.final_value("heat_losses")) /
         D;
}

}  // namespace

TEST(ThermalContactArea, CoarseAndFineSideMeshAgreeWithPcam) {
  const grip::RunResult coarse = run("pcam", 2), fine = run("pcam", 16);
  const grip::RunResult nodal = run("nodal", 2), nodal_fine = run("nodal", 16);
  auto rise = [](const grip::RunResult& r) {
    return r.final_value("mean_contact_temperature") - kT0;
  };
  const double dc = rise(coarse), df = rise(fine), dn = rise(nodal), dnf = rise(nodal_fine);
  const double wc = duhamel_worst(coarse, 0.005), wf = duhamel_worst(fine, 0.005);
  std::printf(
      "mean contact temperature rise at 10 ms: pcam coarse %.4f K, fine side mesh %.4f K "
      "(%.2f %%); nodal coarse %.4f K, fine %.4f K (%.2f %%); Duhamel of the own flux "
      "over the contact area: worst %.2f %% coarse, %.2f %% fine (t > 5 ms); closure "
      "%.1e %.1e %.1e\n",
      dc, df, 100 * (dc / df - 1), dn, dnf, 100 * (dn / dnf - 1), 100 * wc, 100 * wf,
      closure(coarse), closure(fine), closure(nodal));
  EXPECT_GT(df, 5.0);  // not vacuous: the surface heats by several kelvin
  EXPECT_NEAR(dc / df, 1.0, 0.04);
  EXPECT_LT(wc, 0.04);
  EXPECT_LT(wf, 0.04);
  EXPECT_LT(dn / dnf, 0.9);
  for (const auto* r : {&coarse, &fine, &nodal}) EXPECT_LT(std::abs(closure(*r)), 1e-6);
  const char* c = "heat through the contact area, 30 x 15 x 8 mm block, slave bottom + sides";
  grip::test::record(c, "pcam: coarse / fine side mesh temperature rise - 1", dc / df - 1, 0.04)
      .note("6 x 3 x 2 against 6 x 3 x 16 cells");
  grip::test::record(c, "pcam coarse: worst vs Duhamel of the own flux (t > 5 ms)", wc, 0.04);
  grip::test::record(c, "pcam fine: worst vs Duhamel of the own flux (t > 5 ms)", wf, 0.04);
  grip::test::record(c, "nodal: coarse / fine side mesh temperature rise - 1", dn / dnf - 1, -1.0)
      .upper(-0.1)
      .note("side faces dilute the edge flux: expected below -10 %");
  grip::test::record(c, "pcam coarse: energy closure", std::abs(closure(coarse)), 1e-6);
}
