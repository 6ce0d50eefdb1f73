// Requirement: follower pressure loads, displacement constraints and rigid
// plates give the static solution. A linear-elastic block on rollers (bottom z = 0, one edge
// line fixed in x and y) under a top pressure p is in uniaxial stress: eps_zz = -p/E,
// eps_xx = eps_yy = nu p/E, reaction at the base = p A. Damped to a static state.
#include <gtest/gtest.h>

#include <cmath>

#include "app/simulation.hpp"
#include "common/error.hpp"
#include "tests/support/record.hpp"

namespace {

grip::Json scene(const std::string& top) {
  return grip::Json::parse(R"({
    "mesh": {"size": [0.01, 0.01, 0.01], "cells": [3, 3, 3]},
    "material": {"model": "linear_elastic", "E": 1.0e6, "nu": 0.3, "density": 1000.0},
    "damping": {"mass_proportional": 3000.0},
    "constraints": {
      "base": {"nodes": "bottom", "type": "displacement", "component": "z", "value": 0.0},
      "edge_x": {"nodes": "xmin", "type": "displacement", "component": "x", "value": 0.0},
      "edge_y": {"nodes": "ymin", "type": "displacement", "component": "y", "value": 0.0})" +
                           top + R"(},
    "time": {"end": 0.01}
  })");
}

TEST(UniaxialPressure, StaticStrainAndReaction) {
  // p = 1 kPa: strain 1e-3, small enough that the geometric nonlinearity of the follower load
  // (area change ~ nu eps) stays at 1e-3 of the result; the damped transient decays as
  // exp(-alpha t / 2) = exp(-15) by the end. Tolerance 0.5%: both effects are below 0.1%.
  grip::Json s = scene("");
  s["loads"] = grip::Json::parse(
      R"({"top": {"surface": "top", "value": 1000.0,
                  "amplitude": {"type": "smooth_step", "start": 0.0, "end": 0.002}}})");
  grip::RunOptions o;
  o.write_files = false;
  const grip::RunResult r = grip::run_scene(grip::resolve_scene(s), o);
  const double A = 1e-4, p = 1000.0, E = 1e6;
  EXPECT_NEAR(r.final_value("reaction_base_z"), p * A, 5e-3 * p * A);
  // strain energy of the uniaxial state: V p^2 / (2E)
  const double W = 1e-6 * p * p / (2 * E);
  EXPECT_NEAR(r.final_value("strain_energy"), W, 5e-3 * W);
  // work of the load = strain energy + dissipated energy (balance to 0.5%)
  EXPECT_LT(r.final_value("energy_error"), 5e-3);
  const char* up = "uniaxial stress under a follower pressure";
  grip::test::record(up, "base reaction / (p A) - 1",
                     r.final_value("reaction_base_z") / (p * A) - 1, 5e-3)
      .note("transient decayed to e^-15, linear kinematics at 1e-3");
  grip::test::record(up, "strain energy / (V p^2/2E) - 1", r.final_value("strain_energy") / W - 1,
                     5e-3);
  grip::test::record(up, "energy error", r.final_value("energy_error"), 5e-3);
}

TEST(UniaxialPressure, RigidPlateReactionIsTheAppliedForce) {
  // The block between a roller base and a rigid plate held in x and y, at nu = 0 so that the
  // held top does not disturb the uniaxial state: at rest the base carries the plate force and
  // the plate moves down by F L / (E A).
  grip::Json s = grip::Json::parse(R"({
    "mesh": {"size": [0.01, 0.01, 0.01], "cells": [3, 3, 3]},
    "material": {"model": "linear_elastic", "E": 1.0e6, "nu": 0.0, "density": 1000.0},
    "damping": {"mass_proportional": 3000.0},
    "constraints": {
      "base": {"nodes": "bottom", "type": "displacement", "component": "z", "value": 0.0},
      "plate": {"nodes": "top", "type": "rigid_plate", "force": [0, 0, -0.1], "fixed": ["x", "y"],
                "amplitude": {"type": "smooth_step", "start": 0.0, "end": 0.002}}},
    "time": {"end": 0.01}
  })");
  grip::RunOptions o;
  o.write_files = false;
  const grip::RunResult r = grip::run_scene(grip::resolve_scene(s), o);
  // same 0.5% budget as above (transient decayed to exp(-15), linear kinematics at 1e-3)
  EXPECT_NEAR(r.final_value("reaction_base_z"), 0.1, 5e-4);
  EXPECT_DOUBLE_EQ(r.final_value("reaction_plate_z"), -0.1);  // free component: applied force
  EXPECT_NEAR(r.final_value("displacement_plate_z"), -1e-5, 5e-3 * 1e-5);
  EXPECT_LT(r.final_value("energy_error"), 5e-3);
  const char* rp = "uniaxial stress under a rigid plate";
  grip::test::record(rp, "base reaction / F - 1", r.final_value("reaction_base_z") / 0.1 - 1, 5e-3);
  grip::test::record(rp, "plate displacement / (F L / EA) - 1",
                     r.final_value("displacement_plate_z") / -1e-5 - 1, 5e-3);
  grip::test::record(rp, "energy error", r.final_value("energy_error"), 5e-3);
}

TEST(Constraints, PlateNodesCannotCarryAnotherMotion) {
  grip::Json s = grip::Json::parse(R"({
    "constraints": {
      "edge": {"nodes": "xmin", "type": "displacement", "component": "x", "value": 0.0},
      "plate": {"nodes": "top", "type": "rigid_plate", "force": [0, 0, -0.1]}}
  })");
  grip::RunOptions o;
  o.write_files = false;
  try {
    grip::run_scene(grip::resolve_scene(s), o);
    FAIL() << "no error";
  } catch (const grip::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("scene.constraints.edge.nodes: node"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("is on the rigid plate 'plate' (a plate's nodes move "
                                         "with the plate; only a zero motion of a component the "
                                         "plate holds fixed may overlap it)"),
              std::string::npos);
  }
}

}  // namespace
