// Requirement: a rigid body with a spin (scene.rigid_bodies) and the initial velocity of a rigid
// rotation (scene.initial_velocity).
//
// 1. A block spun about an axis at distance d from its centre of mass (prescribed spin w, the
//    translations fixed, every node started with the rigid rotation): the reaction that holds
//    it is the centripetal force -M w^2 (x_cm - c), of magnitude M w^2 d, at every history row.
//    The nodes move on their circles exactly (each step takes them to their rotated place), and
//    the centripetal acceleration of the central difference, 4 r sin^2(w dt/2) / dt^2, is
//    r w^2 (1 - (w dt)^2/12): 1e-8 here, so the bound is 1e-6 of M w^2 d.
// 2. A free spin with no torque keeps its rate (an objective material's forces have no moment
//    about the axis): spin rate to 1e-10, and a free translation started at V moves at V.
// 3. A prescribed spin-up from rest (smooth step) with added inertia: the external work is the
//    kinetic energy of the spun body, 1/2 (sum m r^2 + I_added) w^2, to 1e-6.
// On 2 ranks: tests/mpi/test_ranks_match.cpp (scene `spinning_body`).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "app/simulation.hpp"
#include "tests/support/record.hpp"

namespace {

constexpr double kRho = 1100.0, kW = 20.0, kD = 0.05;

grip::Json block(const std::string& bodies, const std::string& initial, double t_end) {
  return grip::resolve_scene(grip::Json::parse(R"({
    "mesh": {"size": [0.02, 0.02, 0.01], "cells": [2, 2, 1]},
    "material": {"model": "neo_hookean", "density": 1100.0, "C10": 0.5e6, "bulk_modulus": 50.0e6},
    "element": {"formulation": "full"},
    "rigid_bodies": )" + bodies + R"(,
    "initial_velocity": )" + initial + R"(,
    "time": {"end": )" + std::to_string(t_end) +
                                               R"(},
    "output": {"history_interval": 1.0e-3}
  })"));
}

grip::RunResult run(const grip::Json& scene) {
  grip::RunOptions o;
  o.write_files = false;
  return grip::run_scene(scene, o);
}

}  // namespace

TEST(RigidBody, OffAxisSpinReactionIsCentripetal) {
  // axis z through (d, 0, 0); the block's centre of mass is at (0, 0, 0.005)
  const grip::Json s = block(R"({"hub": {"nodes": "all", "axis": [0, 0, 1], "center": [0.05, 0, 0],
      "fixed": ["x", "y", "z"], "spin": {"type": "prescribed", "angular_velocity": 20.0}}})",
                             R"({"type": "rotation", "axis": [0, 0, 1], "point": [0.05, 0, 0],
      "angular_velocity": 20.0})",
                             0.1);
  const grip::RunResult r = run(s);
  const double M = kRho * 0.02 * 0.02 * 0.01, F = M * kW * kW * kD;
  const int rx = r.column("reaction_hub_x"), ry = r.column("reaction_hub_y");
  const int mz = r.column("moment_hub_z"), th = r.column("spin_angle_hub");
  double worst = 0, worst_m = 0;
  // from the second row: the first step starts from the exact v(0) = w a x r, and its reaction's
  // tangential part carries the half-step start of the central difference to v(1/2), the chord
  // velocity turned by w dt/2 (measured 2.1e-4 = w dt/4 of F; the motion itself is exact)
  ASSERT_GT(r.history.size(), 50u);
  for (size_t k = 1; k < r.history.size(); ++k) {
    const auto& row = r.history[k];
    // x_cm - c = R(theta) (-d, 0): the reaction points from the centre of mass to the axis
    const double c = std::cos(row[th]), sn = std::sin(row[th]);
    worst = std::max({worst, std::abs(row[rx] - M * kW * kW * kD * c) / F,
                      std::abs(row[ry] - M * kW * kW * kD * sn) / F});
    worst_m = std::max(worst_m, std::abs(row[mz]) / (F * kD));
  }
  EXPECT_LT(worst, 1e-6);
  EXPECT_LT(worst_m, 1e-6);
  // not vacuous: two radians turned, at the prescribed rate
  EXPECT_NEAR(r.final_value("spin_angle_hub"), kW * 0.1, 1e-9);
  EXPECT_NEAR(r.final_value("spin_rate_hub"), kW, 1e-9);
  EXPECT_LT(std::abs(r.final_value("internal_energy")), 1e-9 * 0.5 * M * kW * kW * kD * kD);
  grip::test::record("block spun off its axis", "reaction / (M w^2 d) - 1", worst, 1e-6);
  grip::test::record("block spun off its axis", "moment / (M w^2 d^2)", worst_m, 1e-6);
}

TEST(RigidBody, FreeSpinKeepsItsRateAndTranslation) {
  const grip::Json s = block(R"({"wheel": {"nodes": "all", "axis": [0, 0, 1],
      "spin": {"type": "free"}}})",
                             R"({"type": "rotation", "axis": [0, 0, 1], "point": [0, 0, 0.005],
      "angular_velocity": 20.0, "velocity": [1.0, 0, 0]})",
                             0.05);
  const grip::RunResult r = run(s);
  const int w = r.column("spin_rate_wheel");
  double worst = 0;
  for (const auto& row : r.history) worst = std::max(worst, std::abs(row[w] - kW) / kW);
  EXPECT_LT(worst, 1e-10);
  EXPECT_NEAR(r.final_value("displacement_wheel_x"), 0.05, 1e-12);
  EXPECT_NEAR(r.final_value("spin_angle_wheel"), kW * 0.05, 1e-9);
  EXPECT_LT(std::abs(r.final_value("external_work")), 1e-10);
  grip::test::record("free spin, no torque", "spin rate relative change", worst, 1e-10);
}

TEST(RigidBody, PrescribedSpinUpWorkIsTheKineticEnergy) {
  const double I_add = 1e-5;
  const grip::Json s =
      block(R"({"rotor": {"nodes": "all", "axis": [0, 0, 1], "center": [0.05, 0, 0],
      "fixed": ["x", "y", "z"], "spin": {"type": "prescribed", "angular_velocity": 20.0,
      "inertia": 1e-5, "amplitude": {"type": "smooth_step", "start": 0.0, "end": 0.02}}}})",
            R"({"type": "none"})", 0.03);
  const grip::RunResult r = run(s);
  // sum m r^2 about the axis: the block's own (a^2 + b^2)/12 plus the parallel axis d^2
  const double M = kRho * 0.02 * 0.02 * 0.01;
  // the lumped masses sit at the nodes: sum over the 3 x 3 x 2 nodes of m_i r_i^2
  double Inodes = 0;
  const double mn[3] = {0.25, 0.5, 0.25};  // lumped shares along x and y of a 2-cell row
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const double x = -0.01 + 0.01 * i, y = -0.01 + 0.01 * j;
      Inodes += M * mn[i] * mn[j] * ((x - kD) * (x - kD) + y * y);
    }
  const double KE = 0.5 * (Inodes + I_add) * kW * kW;
  EXPECT_NEAR(r.final_value("kinetic_energy"), KE, 1e-6 * KE);
  EXPECT_NEAR(r.final_value("external_work"), KE, 1e-6 * KE);
  EXPECT_LT(std::abs(r.final_value("energy_error")), 1e-6);
  grip::test::record("prescribed spin-up", "external work / KE - 1",
                     r.final_value("external_work") / KE - 1, 1e-6);
}

// 4. A damper on the free translations: a free body started at V0 slows as V0 exp(-c t / M)
//    (M the body's mass), so it travels V0 tau (1 - exp(-t / tau)), tau = M / c, and the
//    damper's work (the body's reaction: external work) is the kinetic energy lost, 1/2 M V0^2
//    (exp(-2 t / tau) - 1). The centred damper's error is of second order in dt / tau:
//    tolerance 3 (dt / tau)^2 of the travel and of the energy (dt / tau = 2e-3 here; measured
//    1.2e-6 and 2.5e-6).
TEST(RigidBody, TranslationDamperSlowsTheBodyExponentially) {
  const double M = kRho * 0.02 * 0.02 * 0.01, tau = 0.01, c = M / tau, T = 0.05;
  const grip::Json s = block(R"({"wheel": {"nodes": "all", "axis": [0, 0, 1], "damping": )" +
                                 std::to_string(c) + R"(, "spin": {"type": "free"}}})",
                             R"({"type": "rotation", "axis": [0, 0, 1], "point": [0, 0, 0.005],
      "angular_velocity": 0.0, "velocity": [1.0, 0, 0]})",
                             T);
  const grip::RunResult r = run(s);
  const double travel = tau * (1 - std::exp(-T / tau));
  const double work = 0.5 * M * (std::exp(-2 * T / tau) - 1);
  const double tol = 3 * std::pow(r.dt_initial / tau, 2);
  std::printf("  dt / tau = %.3g, travel error %.3g, work error %.3g\n", r.dt_initial / tau,
              r.final_value("displacement_wheel_x") / travel - 1,
              r.final_value("external_work") / work - 1);
  EXPECT_NEAR(r.final_value("displacement_wheel_x"), travel, tol * travel);
  EXPECT_NEAR(r.final_value("external_work"), work, tol * std::abs(work));
  EXPECT_LT(r.max_energy_error, tol);  // the trapezoidal work of the reaction, O(dt^2) too
  grip::test::record("translation damper", "travel / closed form - 1",
                     r.final_value("displacement_wheel_x") / travel - 1, tol);
}
