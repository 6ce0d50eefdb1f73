// Requirement: several contact pairs in one scene, each with its own history columns beside the
// totals. inputs/examples/block_wall.yaml: a block pressed onto a road (120 N) and against a
// wall (30 N), both frictionless, damped to rest: statics gives the road 120 N and the wall
// 30 N. Tolerance 1e-6 relative: the kinetic energy at the end is 1e-18 J (the residual of
// the damped transient, e^(-alpha t / 2) ~ 1e-8, on forces of O(100 N)).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "app/simulation.hpp"
#include "common/error.hpp"
#include "tests/support/fields_reader.hpp"
#include "tests/support/record.hpp"

namespace {

grip::Json scene() {
  return grip::read_scene_file(std::string(GRIP_SOURCE_DIR) + "/inputs/examples/block_wall.yaml");
}

grip::RunResult run(const grip::Json& s) {
  grip::RunOptions o;
  o.write_files = false;
  return grip::run_scene(grip::resolve_scene(s), o);
}

}  // namespace

TEST(ContactPairs, RoadAndWallCarryTheirStaticLoads) {
  const grip::RunResult r = run(scene());
  const double Nr = r.final_value("normal_force_road"), Nw = r.final_value("normal_force_wall");
  std::printf("road %.9f N (120), wall %.9f N (30), total %.9f N\n", Nr, Nw,
              r.final_value("normal_force"));
  EXPECT_NEAR(Nr, 120.0, 1e-6 * 120.0);
  EXPECT_NEAR(Nw, 30.0, 1e-6 * 30.0);
  EXPECT_NEAR(r.final_value("normal_force"), Nr + Nw, 1e-12 * (Nr + Nw));
  EXPECT_EQ(r.final_value("friction_force_x_road"), 0.0);  // frictionless
  EXPECT_GT(r.final_value("contact_area_wall"), 0.0);
  grip::test::record("two contact pairs, block on a road against a wall", "road N / 120 N - 1",
                     Nr / 120 - 1, 1e-6);
  grip::test::record("two contact pairs, block on a road against a wall", "wall N / 30 N - 1",
                     Nw / 30 - 1, 1e-6);
}

TEST(ContactPairs, PairErrorsNameThePair) {
  grip::Json s = scene();
  s["contact"]["wall"]["master"] = "wal";
  try {
    run(s);
    FAIL() << "no input error";
  } catch (const grip::InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "scene.contact.wall.master: unknown rigid surface 'wal' (scene.rigid_surfaces has: "
              "road, wall)");
  }
  s = scene();
  s["contact"]["wall"]["penalty_scale"] = -1.0;
  try {
    grip::resolve_scene(s);
    FAIL() << "no input error";
  } catch (const grip::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("scene.contact.wall.penalty_scale"), std::string::npos)
        << e.what();
  }
  // the resolved scene of the named form resolves to itself
  const grip::Json r = grip::resolve_scene(scene());
  EXPECT_EQ(grip::resolve_scene(r), r);
}

// A node in two pairs (the bottom xmax edge: on a road sliding in y and against a rubbing wall)
// shows its frictional energy summed over them, its road-facing area the energy-weighted mean
// of its pairs' (as one pair's is over its steps), and the density the energy over that area:
// density x road_facing_area is each node's frictional_energy (1e-12), and over the nodes
// frictional_dissipation (the density and area of the pair with the larger normal force alone
// left it 13 % short).
TEST(ContactPairs, NodeInTwoPairsHasItsWholeEnergyDensity) {
  grip::Json s = scene();
  s["constraints"]["top_plate"]["force"] = {30.0, 0, -120.0};
  s["constraints"]["top_plate"]["fixed"] = {"y"};
  s["rigid_surfaces"]["road"]["velocity"] = {0, 0.5, 0};
  s["rigid_surfaces"]["road"]["amplitude"] = {
      {"type", "smooth_step"}, {"start", 0.002}, {"end", 0.0025}};
  s["contact"]["road"]["friction"] = {{"mu0", 0.6}, {"k", 0.1}};
  s["contact"]["wall"]["friction"] = {{"mu0", 0.3}};
  s["time"]["end"] = 0.005;
  s["output"]["field_interval"] = 5.0e-4;
  grip::RunOptions o;
  o.output_dir = std::string(GRIP_BINARY_DIR) + "/test_tmp/contact_pairs_energy";
  const grip::RunResult r = grip::run_scene(grip::resolve_scene(s), o);
  const double D = r.final_value("frictional_dissipation");
  ASSERT_GT(D, 0.0);
  const auto f = grip_test::read_frames(
      o.output_dir + "/fields.h5",
      {"frictional_energy", "frictional_energy_density", "road_facing_area"});
  const auto &E = f.fields[0].back(), &rho = f.fields[1].back(), &A = f.fields[2].back();
  double sum = 0, worst = 0;
  int both = 0;
  for (size_t i = 0; i < E.size(); ++i) {
    EXPECT_NEAR(rho[i] * A[i], E[i], 1e-12 * D) << "node " << i;
    worst = std::max(worst, std::abs(rho[i] * A[i] - E[i]) / D);
    sum += rho[i] * A[i];
    both += E[i] > 0 && rho[i] > 0;
  }
  EXPECT_NEAR(sum, D, 1e-12 * D);
  EXPECT_GT(both, 0);
  grip::test::record("two contact pairs with friction, edge nodes in both",
                     "sum of density x road_facing_area / frictional_dissipation - 1", sum / D - 1,
                     1e-12);
  grip::test::record("two contact pairs with friction, edge nodes in both",
                     "worst node |density x area - frictional_energy| / dissipation", worst, 1e-12);
}
