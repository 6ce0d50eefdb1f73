// Requirement: a Hertz case. A rigid cylinder (R = 50 mm, the `cylinder`
// master) pressed into a linear-elastic block in plane strain (E = 1 MPa, nu = 0.3): half
// model with a symmetry plane at the contact centre, cells graded towards the contact (first
// cell 0.15 mm for a half-width of 4 mm), the block 10 half-widths wide and deep. Hertz (plane
// strain, rigid indenter on a half-space): a = sqrt(4 P R / (pi E*)), p0 = 2 P / (pi a),
// E* = E / (1 - nu^2), P the contact force per unit length (taken from the run).
// Measured: a +0.1 % (from a fit of p^2 = p0^2 (1 - x^2/a^2) over the contact nodes), p0 at the
// centre +1.5 %; the mesh study (bench/hertz_study.sh) gives the convergence.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "app/simulation.hpp"
#include "tests/support/fields_reader.hpp"
#include "tests/support/record.hpp"

namespace {

TEST(Hertz, RigidCylinderOnPlaneStrainBlock) {
  const std::string dir = std::string(GRIP_BINARY_DIR) + "/test_tmp/hertz";
  std::filesystem::remove_all(dir);
  grip::Json s = grip::Json::parse(R"({
    "mesh": {"size": [0.04, 0.001, 0.04], "cells": [40, 1, 40], "x_grading": 20.0,
             "z_grading": 20.0},
    "material": {"model": "linear_elastic", "E": 1.0e6, "nu": 0.3},
    "damping": {"mass_proportional": 600.0},
    "constraints": {
      "plane_strain": {"nodes": "sides", "type": "displacement", "component": "y", "value": 0.0},
      "symmetry": {"nodes": "xmin", "type": "displacement", "component": "x", "value": 0.0},
      "top_plate": {"nodes": "top", "type": "rigid_plate", "force": [0, 0, -0.138],
                    "fixed": ["x", "y"],
                    "amplitude": {"type": "smooth_step", "start": 0.0, "end": 0.004}}},
    "rigid_surfaces": {"drum": {"type": "cylinder", "point": [-0.02, 0, -0.05],
                                "axis": [0, 1, 0], "radius": 0.05}},
    "contact": {"slave": ["bottom"], "master": "drum", "area": "nodal",
                "friction": {"mu0": 0.0}},
    "time": {"end": 0.03},
    "output": {"history_interval": 1e-3, "field_interval": 0.03}
  })");
  grip::RunOptions o;
  o.output_dir = dir;
  const grip::RunResult r = grip::run_scene(grip::resolve_scene(s), o);
  // static: the dynamic part of the stresses is of order sqrt(KE/IE), below 1e-3 (measured
  // KE/IE = 7e-8), small against the 3 % / 5 % tolerances
  EXPECT_LT(r.final_value("kinetic_energy"), 1e-6 * r.final_value("internal_energy"));
  const auto fr = grip_test::read_last_frame(dir + "/fields.h5", "contact_pressure_nodal");
  const auto u = grip_test::read_last_frame(dir + "/fields.h5", "displacement").field;
  // contact nodes of one face of the slice (y = ymin), x measured from the symmetry plane
  const double xmin = -0.02, ymin = -0.0005;
  std::vector<std::pair<double, double>> xp;
  for (size_t n = 0; n < fr.field.size(); ++n)
    if (fr.x[3 * n + 2] == 0.0 && std::abs(fr.x[3 * n + 1] - ymin) < 1e-12 && fr.field[n] > 0)
      xp.emplace_back(fr.x[3 * n] + u[3 * n] - xmin, fr.field[n]);
  ASSERT_GT(xp.size(), 8u);
  // least squares of p^2 = c0 + c1 x^2: a = sqrt(-c0/c1), p0 = sqrt(c0)
  double s00 = 0, s01 = 0, s11 = 0, b0 = 0, b1 = 0;
  for (const auto& [x, p] : xp) {
    const double X = x * x, Y = p * p;
    s00 += 1, s01 += X, s11 += X * X, b0 += Y, b1 += X * Y;
  }
  const double det = s00 * s11 - s01 * s01;
  const double c0 = (b0 * s11 - b1 * s01) / det, c1 = (s00 * b1 - s01 * b0) / det;
  const double a_fit = std::sqrt(-c0 / c1);
  double p_centre = 0, x_centre = 1;
  for (const auto& [x, p] : xp)
    if (x < x_centre) x_centre = x, p_centre = p;
  const double E = 1e6, nu = 0.3, Es = E / (1 - nu * nu), R = 0.05;
  const double P = 2 * r.final_value("normal_force") / 0.001;  // both halves, per metre
  const double a = std::sqrt(4 * P * R / (M_PI * Es)), p0 = 2 * P / (M_PI * a);
  std::printf("  Hertz a %.4g mm, p0 %.5g Pa; grip a %.4g mm (%+.2f %%), p(0) %.5g Pa (%+.2f %%)\n",
              a * 1e3, p0, a_fit * 1e3, 100 * (a_fit / a - 1), p_centre, 100 * (p_centre / p0 - 1));
  EXPECT_NEAR(a_fit, a, 0.03 * a);       // required: half-width within 3 %
  EXPECT_NEAR(p_centre, p0, 0.05 * p0);  // required: peak pressure within 5 %
  const char* hz = "Hertz, rigid cylinder R = 50 mm on a plane-strain block";
  grip::test::record(hz, "half-width a / a_Hertz - 1", a_fit / a - 1, 0.03)
      .note("fit of p^2 = p0^2 (1 - x^2/a^2); 3 % required");
  grip::test::record(hz, "peak pressure p(0) / p0 - 1", p_centre / p0 - 1, 0.05)
      .note("5 % required; finite block under a rigid plate");
}

}  // namespace
