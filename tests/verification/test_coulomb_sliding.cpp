// Requirements: a held block dragged by a moving road under Coulomb
// friction (k = 0) gives mu_eff = mu0 with either area method; at uniform pressure the friction
// law's pressure dependence mu2/mu1 = (p2/p1)^-k is reproduced; the energy balance closes with
// the road's work and the frictional dissipation; the frictional energy density field
// integrates to the frictional dissipation.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numeric>

#include "app/simulation.hpp"
#include "common/error.hpp"
#include "tests/support/fields_reader.hpp"
#include "tests/support/record.hpp"

namespace {

// A thin block (1 x 20 x 20 mm, so that the friction couple barely changes the pressure)
// under a rigid plate held in x and y, on a road that starts sliding in x at 1 ms.
grip::Json sliding(const std::string& area, double force, double mu0, double k,
                   const std::string& material, double height = 0.001) {
  const int layers = height > 0.002 ? 2 : 1;
  return grip::Json::parse(R"({
    "mesh": {"size": [0.02, 0.02, )" +
                           std::to_string(height) + R"(], "cells": [4, 4, )" +
                           std::to_string(layers) + R"(]},
    "material": )" + material +
                           R"(,
    "damping": {"mass_proportional": 5000.0},
    "constraints": {"top_plate": {"nodes": "top", "type": "rigid_plate", "force": [0, 0, )" +
                           std::to_string(-force) + R"(], "fixed": ["x", "y"],
        "amplitude": {"type": "smooth_step", "start": 0.0, "end": 0.001}}},
    "rigid_surfaces": {"road": {"type": "plane", "velocity": [0.5, 0, 0],
        "amplitude": {"type": "smooth_step", "start": 0.001, "end": 0.0015}}},
    "contact": {"slave": ["bottom"], "master": "road", "area": ")" +
                           area + R"(",
                "friction": {"mu0": )" +
                           std::to_string(mu0) + R"(, "k": )" + std::to_string(k) +
                           R"(, "p_ref": 0.3e6}},
    "time": {"end": 0.006},
    "output": {"history_interval": 2e-5}
  })");
}

const char* kRubber = R"({"model": "neo_hookean", "C10": 0.5e6, "bulk_modulus": 50e6})";
const char* kLinear = R"({"model": "linear_elastic", "E": 3.0e6, "nu": 0.0})";

// mean of a column over the steady part (t > 4 ms: the road is at speed since 1.5 ms, and the
// 5 mm block needs 0.45 mm of shear, ~1 ms, before its bottom slides)
double steady_mean(const grip::RunResult& r, const std::string& col) {
  const int t = r.column("time"), c = r.column(col);
  double s = 0;
  int n = 0;
  for (const auto& row : r.history)
    if (row[t] > 4e-3) s += row[c], ++n;
  return s / n;
}

grip::RunResult run(const grip::Json& s, const std::string& dir = "") {
  grip::RunOptions o;
  o.write_files = !dir.empty();
  o.output_dir = dir;
  return grip::run_scene(grip::resolve_scene(s), o);
}

class Coulomb : public ::testing::TestWithParam<std::string> {};

TEST_P(Coulomb, MuEffEqualsMu0AndEnergyCloses) {
  // A 5 mm rubber block (on the 1 mm layer of near-incompressible rubber the lateral bulge at
  // the edges turns part of the slip into y, and mu_eff = |F|/N is 0.2885: physics, not a
  // test of the friction law).
  const grip::RunResult r = run(sliding(GetParam(), 120.0, 0.3, 0.0, kRubber, 0.005));
  // 0.5%: every bottom node slides (status 2) at the road speed (measured 0.03% low)
  std::printf("  %s: mu_eff %.6f (mu0 0.3), energy_error final %.3g, max %.3g\n",
              GetParam().c_str(), steady_mean(r, "mu_eff"), r.final_value("energy_error"),
              r.max_energy_error);
  EXPECT_NEAR(steady_mean(r, "mu_eff"), 0.3, 0.005 * 0.3);
  const std::string cs = "Coulomb sliding k = 0, 20 x 20 x 5 mm block, " + GetParam();
  grip::test::record(cs, "mu_eff / mu0 - 1", steady_mean(r, "mu_eff") / 0.3 - 1, 0.005)
      .note("every bottom node slides at the road speed");
  grip::test::record(cs, "final energy error", r.final_value("energy_error"), 0.01)
      .note("road work = friction + elastic stick energy");
  grip::test::record(cs, "max energy error", r.max_energy_error, 0.01);
  // the road's work goes into friction (and the penalty / elastic-stick energy): 1% of the
  // largest energy (the required bound; measured 3e-4)
  EXPECT_LT(r.final_value("energy_error"), 0.01);
  EXPECT_LT(r.max_energy_error, 0.01);
  EXPECT_GT(r.final_value("frictional_dissipation"), 0.5 * r.final_value("external_work"));
}

INSTANTIATE_TEST_SUITE_P(Areas, Coulomb, ::testing::Values("nodal", "pcam"));

TEST(PressureDependence, RatioOfMuAtTwoUniformPressures) {
  // nu = 0: the plate's compression leaves the pressure uniform (no bulging), p = F / A;
  // mu2/mu1 = (p2/p1)^-k = 4^-0.2 within 0.5% (measured 0.05%: the friction couple of the
  // 1 mm block)
  const double k = 0.2;
  for (const std::string area : {"pcam", "nodal"}) {
    const double mu1 = steady_mean(run(sliding(area, 120.0, 0.5, k, kLinear)), "mu_eff");
    const double mu2 = steady_mean(run(sliding(area, 480.0, 0.5, k, kLinear)), "mu_eff");
    std::printf("  %s: mu1 %.6f mu2 %.6f ratio %.6f (law %.6f)\n", area.c_str(), mu1, mu2,
                mu2 / mu1, std::pow(4.0, -k));
    EXPECT_NEAR(mu2 / mu1, std::pow(4.0, -k), 0.005 * std::pow(4.0, -k)) << area;
    // at p = p_ref (120 N on 4 cm^2 = 0.3 MPa) mu = mu0
    EXPECT_NEAR(mu1, 0.5, 0.005 * 0.5) << area;
    const std::string cp = "uniform pressure 0.3 and 1.2 MPa, k = 0.2, " + area;
    grip::test::record(cp, "(mu2/mu1) / 4^-0.2 - 1", mu2 / mu1 / std::pow(4.0, -k) - 1, 0.005)
        .note("nu = 0, 1 mm layer: uniform pressure");
    grip::test::record(cp, "mu1 / mu0 - 1 at p_ref", mu1 / 0.5 - 1, 0.005);
  }
}

// The energy map integrates: frictional_energy (J per node) sums to frictional_dissipation,
// and frictional_energy_density (J/m^2 per unit road-facing area) times road_facing_area does
// too, to rounding. On this flat block the road-facing area is the node's share of the bottom
// faces, not diluted by the side faces (slave bottom + sides): an edge node has half and a
// corner a quarter of an inner node's area (nodal counting would give 0.75 and 0.5 here, the
// side faces being half as high as wide). The block is compressed by 10 % (E = 3 MPa under
// 0.3 MPa), so its bottom is larger than in the reference: the shares are compared, not areas.
TEST(FrictionalEnergyDensity, IntegratesToTheDissipation) {
  const std::string dir = std::string(GRIP_BINARY_DIR) + "/test_tmp/energy_density";
  std::filesystem::remove_all(dir);
  grip::Json scene = sliding("pcam", 120.0, 0.3, 0.0, kRubber, 0.005);
  scene["contact"]["slave"] = grip::Json::array({"bottom", "sides"});
  const grip::RunResult r = run(scene, dir);
  const auto fr = grip_test::read_last_frame(dir + "/fields.h5", "frictional_energy_density");
  const auto fe = grip_test::read_last_frame(dir + "/fields.h5", "frictional_energy");
  const auto fa = grip_test::read_last_frame(dir + "/fields.h5", "road_facing_area");
  const std::vector<double>& x = fr.x;
  const std::vector<double>& e = fr.field;
  ASSERT_EQ(e.size(), 75u);
  double sum_energy = 0, integral = 0;
  double inner = 0, edge = 0, corner = 0;  // mean road-facing area of each kind of bottom node
  int n_inner = 0, n_edge = 0, n_corner = 0;
  for (int n = 0; n < 75; ++n) {
    sum_energy += fe.field[n];
    integral += e[n] * fa.field[n];
    if (x[3 * n + 2] != 0.0) {
      EXPECT_EQ(e[n], 0.0);  // side nodes above the bottom never touch the road
      continue;
    }
    const bool ex = std::abs(std::abs(x[3 * n]) - 0.01) < 1e-12;
    const bool ey = std::abs(std::abs(x[3 * n + 1]) - 0.01) < 1e-12;
    if (ex && ey)
      corner += fa.field[n], ++n_corner;
    else if (ex || ey)
      edge += fa.field[n], ++n_edge;
    else
      inner += fa.field[n], ++n_inner;
  }
  inner /= n_inner, edge /= n_edge, corner /= n_corner;
  const double FD = r.final_value("frictional_dissipation");
  EXPECT_GT(FD, 0.0);
  std::printf(
      "  sum of frictional_energy %.12g J, density x road-facing area %.12g J, "
      "frictional_dissipation %.12g J; road-facing area edge/inner %.4f corner/inner "
      "%.4f, inner %.4g m^2 (reference 2.5e-5)\n",
      sum_energy, integral, FD, edge / inner, corner / inner, inner);
  EXPECT_NEAR(sum_energy, FD, 1e-10 * FD);
  EXPECT_NEAR(integral, FD, 1e-10 * FD);
  // the bottom of the block deforms unevenly (it bulges more at the edges): 5 % of the share
  EXPECT_NEAR(edge / inner, 0.5, 0.05 * 0.5);
  EXPECT_NEAR(corner / inner, 0.25, 0.05 * 0.25);
  grip::test::record("frictional energy field", "sum / frictional_dissipation - 1",
                     sum_energy / FD - 1, 1e-10)
      .note("rounding only");
  grip::test::record("frictional energy density field",
                     "integral over road_facing_area / frictional_dissipation - 1",
                     integral / FD - 1, 1e-10)
      .note("rounding only");
  grip::test::record("road-facing area, slave bottom + sides", "edge / inner node - 0.5",
                     edge / inner - 0.5, 0.025)
      .note("nodal counting of the side faces: 0.75");
  grip::test::record("road-facing area, slave bottom + sides", "corner / inner node - 0.25",
                     corner / inner - 0.25, 0.0125)
      .note("nodal counting of the side faces: 0.5");
}

}  // namespace

// The road's velocity turned by a slip angle about its normal (rigid_surfaces.<name>.slip_angle):
// the block slides along the turned direction, so the friction force turns with it:
// Fy/Fx = tan(beta), |F| = mu0 N. nu = 0 keeps the slip free of bulging (the slip direction is
// the road's); 0.5 % as for mu_eff above.
TEST(SlipAngle, FrictionTurnsWithTheRoad) {
  grip::Json s = sliding("pcam", 120.0, 0.5, 0.0, kLinear);
  s["rigid_surfaces"]["road"]["slip_angle"] = grip::Json::parse(R"({"value": 30.0})");
  const grip::RunResult r = run(s);
  const double fx = steady_mean(r, "friction_force_x"), fy = steady_mean(r, "friction_force_y");
  const double N = steady_mean(r, "normal_force");
  std::printf("  30 deg: Fy/Fx %.6f (tan 30 %.6f), |F|/N %.6f, energy error %.3g\n", fy / fx,
              std::tan(M_PI / 6), std::hypot(fx, fy) / N, r.max_energy_error);
  EXPECT_NEAR(fy / fx, std::tan(M_PI / 6), 0.005 * std::tan(M_PI / 6));
  EXPECT_NEAR(std::hypot(fx, fy) / N, 0.5, 0.005 * 0.5);
  EXPECT_LT(r.max_energy_error, 0.01);  // the turned road's work is in the external work
  grip::test::record("road turned by 30 deg, Coulomb, 1 mm block", "(Fy/Fx) / tan 30 - 1",
                     fy / fx / std::tan(M_PI / 6) - 1, 0.005);
}

// A table amplitude turns it in one step during the run: 0 until 3 ms, 90 deg from 3.2 ms on.
// After the step the friction is along +y (Fx/Fy < 1 %, |F| = mu0 N within 0.5 %); the
// change of direction is work done by the road (the energy balance still closes).
TEST(SlipAngle, TableStepsTheAngleDuringTheRun) {
  grip::Json s = sliding("nodal", 120.0, 0.5, 0.0, kLinear);
  s["rigid_surfaces"]["road"]["slip_angle"] = grip::Json::parse(
      R"({"value": 1.0, "amplitude": {"type": "table", "times": [0.0, 0.003, 0.0032],
          "values": [0.0, 0.0, 90.0]}})");
  const grip::RunResult r = run(s);
  const double fx = steady_mean(r, "friction_force_x"), fy = steady_mean(r, "friction_force_y");
  const double N = steady_mean(r, "normal_force");
  std::printf("  0 -> 90 deg: Fx/Fy %.3g, Fy/N %.6f, energy error %.3g\n", fx / fy, fy / N,
              r.max_energy_error);
  EXPECT_LT(std::abs(fx / fy), 0.01);
  EXPECT_NEAR(fy / N, 0.5, 0.005 * 0.5);
  EXPECT_LT(r.max_energy_error, 0.01);
}

TEST(SlipAngle, OnlyForPlanes) {
  grip::Json s = sliding("nodal", 120.0, 0.5, 0.0, kLinear);
  s["rigid_surfaces"]["road"] = grip::Json::parse(
      R"({"type": "cylinder", "point": [0, 0, -0.5], "radius": 0.5, "slip_angle": {"value": 2.0}})");
  EXPECT_THROW(run(s), grip::InputError);
}

// output.average_window on the held block under uniform pressure (nu = 0, 1 mm, fully sliding
// at 0.5 m/s from 1.5 ms): over the window [3, 5] ms every inner bottom node has the time-mean
// pressure p = F/A = 0.3 MPa, the slip rate of the road 0.5 m/s, and the frictional energy per
// unit area per metre slid mu p = 0.15 MJ/m^2/m (1 %: the pressure's 0.05 % and the elastic
// stick's share of the tangential work); the nodes' window energies sum to the dissipation of
// the window in the history (exact_times rows at 3 and 5 ms; 1 %: the window runs from the
// first step at or after its start to the last before its end, 2e-3 s against steps of ~1e-7 s).
TEST(AverageWindow, MeansOfASlidingBlock) {
  const std::string dir = std::string(GRIP_BINARY_DIR) + "/test_tmp/average_window";
  std::filesystem::remove_all(dir);
  grip::Json s = sliding("pcam", 120.0, 0.5, 0.0, kLinear);
  s["output"]["average_window"] = grip::Json::parse(R"({"start": 0.003, "end": 0.005})");
  s["output"]["exact_times"] = true;
  s["output"]["history_interval"] = 1e-3;
  const grip::RunResult r = run(s, dir);
  const auto p = grip_test::read_last_frame(dir + "/fields.h5", "mean_contact_pressure");
  const auto v = grip_test::read_last_frame(dir + "/fields.h5", "mean_slip_rate");
  const auto e = grip_test::read_last_frame(dir + "/fields.h5", "frictional_energy_per_metre");
  const auto a = grip_test::read_last_frame(dir + "/fields.h5", "road_facing_area");
  const double travel = 0.5 * 0.002;
  double sum = 0, pmax = 0, pmin = 1e300;
  int inner = 0;
  for (size_t n = 0; n < p.field.size(); ++n) {
    sum += e.field[n] * a.field[n] * travel;
    const double* x = &p.x[3 * n];
    if (x[2] != 0.0 || std::abs(x[0]) > 0.009 || std::abs(x[1]) > 0.009) continue;
    ++inner;
    pmax = std::max(pmax, p.field[n]), pmin = std::min(pmin, p.field[n]);
    EXPECT_NEAR(p.field[n], 0.3e6, 0.01 * 0.3e6) << n;
    EXPECT_NEAR(v.field[n], 0.5, 0.01 * 0.5) << n;
    EXPECT_NEAR(e.field[n], 0.15e6, 0.01 * 0.15e6) << n;
  }
  EXPECT_EQ(inner, 9);
  double d3 = NAN, d5 = NAN;
  const int ct = r.column("time"), cd = r.column("frictional_dissipation");
  for (const auto& row : r.history) {
    if (std::abs(row[ct] - 0.003) < 1e-12) d3 = row[cd];
    if (std::abs(row[ct] - 0.005) < 1e-12) d5 = row[cd];
  }
  std::printf("  inner nodes: mean pressure %.6g-%.6g Pa, window energy %.6g J, history %.6g J\n",
              pmin, pmax, sum, d5 - d3);
  ASSERT_TRUE(std::isfinite(d3) && std::isfinite(d5));
  EXPECT_NEAR(sum, d5 - d3, 0.01 * (d5 - d3));
  grip::test::record("average window, sliding block", "window energy / history - 1",
                     sum / (d5 - d3) - 1, 0.01);
}

TEST(AverageWindow, BadWindowIsAnInputError) {
  grip::Json s = sliding("pcam", 120.0, 0.5, 0.0, kLinear);
  s["output"]["average_window"] = grip::Json::parse(R"({"start": 0.004, "end": 0.003})");
  EXPECT_THROW(run(s), grip::InputError);
}
