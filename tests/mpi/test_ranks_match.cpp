// Requirement: a scene run on 2 ranks gives the history of the 1-rank run to 1e-10 relative,
// every column, for every kind of external work (rigid plate, pressure, prescribed velocity
// and displacement, moving road). Both runs happen inside this 2-rank job: the reference with a
// serial communicator on each process, then the distributed one. The same executable also runs
// on 3 ranks (mpi_test_ranks_match_3), where the middle rank both owns shared nodes and has
// ghosts: the ghost update must read the ghosts' rows of the exchange, not the first rows.
#include <gtest/gtest.h>

#include <Tpetra_Core.hpp>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "app/simulation.hpp"
#include "common/error.hpp"
#include "input/json_tree.hpp"
#include "tests/support/record.hpp"
#include "tests/support/tube_scene.hpp"

namespace {

// A block pressed onto a road that then slides (contact with PCAM areas and the
// pressure-dependent friction law): the areas are assembled over ranks every step.
grip::Json sliding_scene(const std::string& area) {
  return grip::Json::parse(R"({
    "mesh": {"generator": "box", "size": [0.02, 0.02, 0.005], "cells": [6, 6, 2]},
    "material": {"model": "neo_hookean", "C10": 0.5e6, "bulk_modulus": 50e6},
    "damping": {"mass_proportional": 3000.0},
    "constraints": {
      "plate": {"nodes": "top", "type": "rigid_plate", "force": [0, 0, -120.0], "fixed": ["x", "y"],
                "amplitude": {"type": "smooth_step", "start": 0.0, "end": 0.001}}},
    "rigid_surfaces": {"road": {"type": "plane", "velocity": [0.5, 0, 0],
                                "amplitude": {"type": "smooth_step", "start": 0.001, "end": 0.0015}}},
    "contact": {"slave": ["bottom", "sides"], "master": "road", "area": ")" +
                           area + R"(",
                "friction": {"mu0": 0.8, "k": 0.1}},
    "time": {"end": 0.003},
    "output": {"history_interval": 5e-5}
  })");
}

// A neo-Hookean block with its bottom fixed, loaded on its top by one kind of external work:
// a follower pressure (0.15 MPa), a prescribed velocity or a prescribed displacement, each
// smooth-stepped on. The loaded faces and nodes cross the partition, so that ghost nodes carry
// load: the external work must not use their velocities before the exchange updates them.
grip::Json loaded_scene(const std::string& kind) {
  std::string load, constraint;
  if (kind == "pressure_top")
    load = R"("top_pressure": {"surface": "top", "value": 1.5e5,
               "amplitude": {"type": "smooth_step", "start": 0.0, "end": 0.001}})";
  if (kind == "velocity_top")
    constraint = R"(, "push": {"nodes": "top", "type": "velocity", "component": "z", "value": -0.2,
                  "amplitude": {"type": "smooth_step", "start": 0.0, "end": 0.001}})";
  if (kind == "displacement_top")
    constraint = R"(, "push": {"nodes": "top", "type": "displacement", "component": "x",
                  "value": 2e-4, "amplitude": {"type": "smooth_step", "start": 0.0, "end": 0.001}})";
  return grip::Json::parse(R"({
    "mesh": {"generator": "box", "size": [0.02, 0.02, 0.01], "cells": [6, 6, 4]},
    "material": {"model": "neo_hookean", "C10": 0.5e6, "bulk_modulus": 50e6},
    "constraints": {
      "base": {"nodes": "bottom", "type": "displacement", "component": "all", "value": 0.0})" +
                           constraint + R"(},
    "loads": {)" + load + R"(},
    "time": {"end": 0.0015},
    "output": {"history_interval": 5e-5}
  })");
}

grip::Json block_scene(const std::string& formulation) {
  if (formulation == "two_parts") {
    // two parts (F-bar tread, 1-point backing) pressed and sliding: inputs/examples
    grip::Json s = grip::read_scene_file(std::string(GRIP_SOURCE_DIR) +
                                         "/inputs/examples/two_part_block.yaml");
    s["mesh"]["file"] = std::string(GRIP_SOURCE_DIR) + "/inputs/examples/two_part_block.msh";
    s["time"]["end"] = 0.004;
    s["output"]["history_interval"] = 5e-5;
    return s;
  }
  if (formulation == "two_pairs") {
    // a block on a road and against a wall: two contact pairs
    grip::Json s =
        grip::read_scene_file(std::string(GRIP_SOURCE_DIR) + "/inputs/examples/block_wall.yaml");
    s["time"]["end"] = 0.003;
    s["output"]["history_interval"] = 5e-5;
    return s;
  }
  if (formulation == "spinning_body")
    // a block's top as a rigid body with a free spin about z, pressed onto a road that slides
    // under it, and twisted by a torque against friction: the body's force and moment sums
    // cross the partition
    return grip::Json::parse(R"({
      "mesh": {"generator": "box", "size": [0.02, 0.02, 0.005], "cells": [6, 6, 2]},
      "material": {"model": "neo_hookean", "C10": 0.5e6, "bulk_modulus": 50e6},
      "damping": {"mass_proportional": 3000.0},
      "rigid_bodies": {"top": {"nodes": "top", "axis": [0, 0, 1], "force": [0, 0, -120.0],
          "fixed": ["x", "y"], "amplitude": {"type": "smooth_step", "start": 0.0, "end": 0.001},
          "spin": {"type": "free", "inertia": 1e-6, "torque": 0.5,
                   "amplitude": {"type": "smooth_step", "start": 0.001, "end": 0.002}}}},
      "initial_velocity": {"type": "rotation", "axis": [0, 0, 1], "angular_velocity": 1.0},
      "rigid_surfaces": {"road": {"type": "plane", "velocity": [0.3, 0, 0],
          "amplitude": {"type": "smooth_step", "start": 0.001, "end": 0.0015}}},
      "contact": {"slave": ["bottom"], "master": "road", "friction": {"mu0": 0.8, "k": 0.1}},
      "time": {"end": 0.003},
      "output": {"history_interval": 5e-5}
    })");
  if (formulation == "membrane_tube") {
    // a rubber tube with hoop cords on its inner surface, inflated: the membranes' forces,
    // masses and stable step cross the partition (each rank writes its own copy of the mesh)
    grip::test::Tube tb;
    tb.around = 16;
    const std::string mesh = std::string(GRIP_BINARY_DIR) + "/test_tmp/tube_rank" +
                             std::to_string(Tpetra::getDefaultComm()->getRank()) + ".msh";
    std::filesystem::create_directories(std::string(GRIP_BINARY_DIR) + "/test_tmp");
    grip::test::write_tube_mesh(tb, mesh);
    grip::Json s = grip::test::tube_scene(tb, mesh);
    s["time"]["end"] = 0.004;
    return s;
  }
  if (formulation == "linear_elastic_tapered" || formulation == "mooney_rivlin_tapered") {
    // the sliding block as a tapered block graded towards the road, with the other two
    // materials: linear elastic with the default element, Mooney-Rivlin with assumed_strain.
    // To 1.5 ms, the end of the road's ramp: from 1.7 ms on this block's sliding amplifies
    // any round-off (the histories of 1 and 2 ranks part by 1e-13, 1e-10 and 1e-3 of their
    // columns' largest values at 1.7, 2.0 and 2.2 ms, and so do two 1-rank runs whose road
    // speeds differ by 2e-14 relative), so that a later row would compare the amplification,
    // not the exchange.
    grip::Json s = sliding_scene("pcam");
    s["time"]["end"] = 0.0015;
    s["mesh"] = grip::Json::parse(R"({"generator": "tapered_block", "size": [0.02, 0.02, 0.005],
        "top_size": [0.014, 0.016], "cells": [6, 6, 3], "z_grading": 2.0})");
    if (formulation == "linear_elastic_tapered") {
      s["material"] = grip::Json::parse(R"({"model": "linear_elastic", "E": 3.0e6, "nu": 0.49})");
    } else {
      s["material"] = grip::Json::parse(
          R"({"model": "mooney_rivlin", "C10": 0.4e6, "C01": 0.1e6, "bulk_modulus": 50e6})");
      s["element"] = grip::Json::parse(R"({"formulation": "assumed_strain"})");
    }
    return s;
  }
  if (formulation == "contact_pcam") return sliding_scene("pcam");
  if (formulation == "contact_nodal") return sliding_scene("nodal");
  if (formulation.find("_top") != std::string::npos) return loaded_scene(formulation);
  // A block on a fixed base, pressed by a rigid plate, with a pressure load on one side and
  // Rayleigh damping: every part of the step that crosses ranks is used.
  return grip::Json::parse(R"({
    "mesh": {"generator": "box", "size": [0.02, 0.02, 0.01], "cells": [6, 6, 4]},
    "material": {"model": "neo_hookean", "C10": 0.5e6, "bulk_modulus": 50e6},
    "element": {"formulation": ")" +
                           formulation + R"("},
    "damping": {"mass_proportional": 500.0},
    "constraints": {
      "base": {"nodes": "bottom", "type": "displacement", "component": "all", "value": 0.0},
      "plate": {"nodes": "top", "type": "rigid_plate", "force": [0, 0, -100.0], "fixed": ["x"],
                "amplitude": {"type": "smooth_step", "start": 0.0, "end": 0.001}}},
    "loads": {"side": {"surface": "xmin", "value": 2.0e4,
                       "amplitude": {"type": "ramp", "start": 0.0, "end": 0.001}}},
    "time": {"end": 0.0015},
    "output": {"history_interval": 5e-5}
  })");
}

// worst: the largest difference over all columns and rows, relative to the column's scale
void compare(const grip::RunResult& one, const grip::RunResult& two, double& worst) {
  worst = 0;
  ASSERT_EQ(one.columns, two.columns);
  ASSERT_EQ(one.history.size(), two.history.size());
  EXPECT_EQ(one.steps, two.steps);
  // the element that sets the first step is named the same way on any number of ranks
  EXPECT_GE(one.dt_element, 0);
  EXPECT_EQ(one.dt_element, two.dt_element);
  // Relative to the largest magnitude of the column's vector: the three components of a
  // reaction or displacement share one scale, because a component that is zero up to round-off
  // (the reaction across a plane of symmetry, 1e-14 N against 100 N) has no relative accuracy.
  auto group = [](const std::string& name) {
    const bool vec = name.rfind("reaction_", 0) == 0 || name.rfind("displacement_", 0) == 0 ||
                     name.rfind("friction_force_", 0) == 0 || name.rfind("moment_", 0) == 0;
    return vec ? name.substr(0, name.size() - 1) : name;
  };
  for (size_t c = 0; c < one.columns.size(); ++c) {
    // the tube's plane-strain hold: the z reactions of its two ends cancel, the net is
    // round-off (1e-17 N against the 60 N of the pressure) with no digits to compare
    if (one.columns[c] == "reaction_plane_z") continue;
    double scale = 0;
    for (size_t k = 0; k < one.columns.size(); ++k)
      if (group(one.columns[k]) == group(one.columns[c]))
        for (const auto& row : one.history) scale = std::max(scale, std::abs(row[k]));
    // energy_error = |E - E0| / max(KE, IE, |WK|) of its row: compared as the energy it
    // stands for, |E - E0| in J, against the run's largest energy (as every other energy
    // column is against its own largest value). Early in a ramp the row's energies are 1e-9 J
    // and the ratio's own digits are round-off of the sums over ranks.
    const bool energy_error = one.columns[c] == "energy_error";
    const int cKE = one.column("kinetic_energy"), cIE = one.column("internal_energy"),
              cW = one.column("external_work");
    auto denom = [&](const std::vector<double>& row) {
      return std::max({row[cKE], row[cIE], std::abs(row[cW])});
    };
    if (energy_error) {
      scale = 0;
      for (const auto& row : one.history) scale = std::max(scale, denom(row));
    }
    for (size_t r = 0; r < one.history.size(); ++r) {
      const double diff = std::abs(one.history[r][c] - two.history[r][c]) *
                          (energy_error ? denom(one.history[r]) : 1.0);
      if (scale > 0) worst = std::max(worst, diff / scale);
      EXPECT_LE(diff, 1e-10 * scale + 1e-300) << one.columns[c] << " row " << r << ": "
                                              << one.history[r][c] << " vs " << two.history[r][c];
    }
  }
}

class RanksMatch : public ::testing::TestWithParam<std::string> {};

TEST_P(RanksMatch, HistoryEqualsOneRank) {
  const grip::Json scene = grip::resolve_scene(block_scene(GetParam()));
  grip::RunOptions serial;
  serial.write_files = false;
  serial.serial = true;
  const grip::RunResult one = grip::run_scene(scene, serial);
  EXPECT_EQ(one.ranks, 1);
  grip::RunOptions dist;
  dist.output_dir = std::string(GRIP_BINARY_DIR) + "/test_tmp/mpi_" + GetParam();
  const grip::RunResult two = grip::run_scene(scene, dist);
  const int ranks = Tpetra::getDefaultComm()->getSize();  // 2, or 3 (mpi_test_ranks_match_3)
  EXPECT_GE(ranks, 2);
  EXPECT_EQ(two.ranks, ranks);
  const std::string vs = "1 rank vs " + std::to_string(ranks) + " ranks, ";
  double worst = 0;
  compare(one, two, worst);
  grip::test::record(vs + GetParam(), "worst history difference / column scale", worst, 1e-10)
      .note("the reference with a serial communicator inside the same job");
  if (GetParam().find("_top") != std::string::npos) {
    // not vacuous: the load does work, and the balance closes on 2 ranks as on 1
    EXPECT_GT(std::abs(one.final_value("external_work")), 1e-4);
    EXPECT_LT(two.max_energy_error, 1e-2);
    grip::test::record(vs + GetParam(), std::to_string(ranks) + "-rank max energy error",
                       two.max_energy_error, 1e-2);
  }
  if (GetParam() == "membrane_tube") {
    // not vacuous: the cords carry the pressure
    EXPECT_GT(one.final_value("membrane_energy_hoop"), 0.5 * one.final_value("internal_energy"));
  }
  if (GetParam() == "spinning_body") {
    // not vacuous: the top turns and the torque does work against friction
    EXPECT_GT(std::abs(one.final_value("spin_angle_top")), 1e-4);
    EXPECT_GT(one.final_value("external_work"), 1e-6);
    EXPECT_NEAR(one.final_value("normal_force"), 120.0, 5.0);
  }
  if (GetParam().rfind("contact", 0) == 0) {
    // the comparison is not vacuous: the block is pressed (120 N) and dragged by the road
    EXPECT_NEAR(one.final_value("normal_force"), 120.0, 5.0);
    EXPECT_GT(one.final_value("friction_force_x"), 10.0);
  }
  if (Tpetra::getDefaultComm()->getRank() == 0) {
    // one output set, written by rank 0, that says how many ranks it ran on
    std::ifstream in(dist.output_dir + "/summary.json");
    ASSERT_TRUE(in.good());
    const auto s = grip::Json::parse(in);
    EXPECT_EQ(s.at("ranks").get<int>(), ranks);
    EXPECT_EQ(s.at("status").get<std::string>(), "ok");
    EXPECT_TRUE(std::filesystem::exists(dist.output_dir + "/fields.h5"));
    // every rank's timers, one entry per rank; the time loop holds the element loop
    const auto& rt = s.at("rank_timers");
    ASSERT_EQ(rt.at("elements_s").size(), size_t(ranks));
    ASSERT_EQ(rt.at("steps_s").size(), size_t(ranks));
    EXPECT_EQ(rt.at("steps_s")[0].get<double>(), s.at("timers").at("steps_s").get<double>());
    for (int r = 0; r < ranks; ++r) {
      EXPECT_GT(rt.at("elements_s")[r].get<double>(), 0.0) << "rank " << r;
      EXPECT_GE(rt.at("steps_s")[r].get<double>(), rt.at("elements_s")[r].get<double>());
    }
    EXPECT_TRUE(one.rank_timers.empty());  // the serial reference has none
  }
}

INSTANTIATE_TEST_SUITE_P(Scenes, RanksMatch,
                         ::testing::Values("reduced", "fbar", "contact_pcam", "contact_nodal",
                                           "pressure_top", "velocity_top", "displacement_top",
                                           "two_parts", "two_pairs", "spinning_body",
                                           "membrane_tube", "linear_elastic_tapered",
                                           "mooney_rivlin_tapered"));

}  // namespace

// The time-step watchdog on several ranks: the block of block_compress crushed by a force of
// 1 MN stops at the same step and time with the same stable step as on 1 rank, on every rank
// (each throws), and rank 0's summary.json says numerical_failure with the line. The element
// named may differ: mirror-image elements have the same step to round-off.
TEST(RanksWatchdog, TimeStepCollapseStopsAtTheSameStep) {
  grip::Json s =
      grip::read_scene_file(std::string(GRIP_SOURCE_DIR) + "/inputs/examples/block_compress.yaml");
  s["constraints"]["top_plate"]["force"] = grip::Json::parse("[0, 0, -1.0e6]");
  const grip::Json scene = grip::resolve_scene(s);
  auto stop_line = [&](grip::RunOptions o) {
    try {
      grip::run_scene(scene, o);
    } catch (const grip::NumericalFailure& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  grip::RunOptions serial;
  serial.write_files = false;
  serial.serial = true;
  grip::RunOptions dist;
  dist.output_dir = std::string(GRIP_BINARY_DIR) + "/test_tmp/mpi_dt_watchdog";
  const std::string one = stop_line(serial), two = stop_line(dist);
  ASSERT_NE(one.find("the stable time step fell to"), std::string::npos) << one;
  ASSERT_NE(two.find("; element "), std::string::npos) << two;
  EXPECT_EQ(one.substr(0, one.find("; element ")), two.substr(0, two.find("; element ")));
  if (Tpetra::getDefaultComm()->getRank() == 0) {
    std::ifstream in(dist.output_dir + "/summary.json");
    ASSERT_TRUE(in.good());
    const auto j = grip::Json::parse(in);
    EXPECT_EQ(j.at("status").get<std::string>(), "numerical_failure");
    EXPECT_NE(j.at("message").get<std::string>().find("the stable time step fell"),
              std::string::npos);
  }
}
