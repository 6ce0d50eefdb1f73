// Requirement: on 2 ranks an error that only one rank's part of the mesh shows stops every rank
// with the error of 1 rank (no rank waits in a collective the others left): an element that
// inverts on one rank (exit 3 with its global id), nodes claimed by two constraints where only
// one rank holds them (input errors naming the node); and a thermal scene whose mesh gives a
// rank no node writes its frames (the surface temperature's gather on every rank) and matches
// the 1-rank run. A hang here is a test timeout.
#include <gtest/gtest.h>

#include <Tpetra_Core.hpp>
#include <cmath>
#include <string>

#include "app/simulation.hpp"
#include "common/error.hpp"

namespace {

const std::string kDir = std::string(GRIP_BINARY_DIR) + "/test_tmp/errors_ranks";

// a 2 x 1 x 1 or 4 x 1 x 1 box: rank 1 gets the xmax end
grip::Json box(int nx) {
  return {{"mesh", {{"size", {0.02, 0.01, 0.01}}, {"cells", {nx, 1, 1}}}},
          {"material", {{"model", "neo_hookean"}, {"C10", 0.5e6}, {"bulk_modulus", 5.0e6}}},
          {"time", {{"end", 1.0e-3}}}};
}

template <class E>
std::string error_of(const grip::Json& scene, const std::string& dir) {
  grip::RunOptions o;
  o.output_dir = kDir + "/" + dir;
  try {
    grip::run_scene(grip::resolve_scene(scene), o);
  } catch (const E& e) {
    return e.what();
  }
  return "<no error>";
}

}  // namespace

TEST(ErrorsRanks, InversionOnOneRankStopsEveryRank) {
  // the xmax face driven at 1000 m/s through the block: element 1 (rank 1's) inverts at step 1
  grip::Json s = box(2);
  s["element"] = {{"formulation", "full"}};
  s["constraints"] = {
      {"hold", {{"nodes", "xmin"}, {"type", "displacement"}, {"component", "all"}}},
      {"push", {{"nodes", "xmax"}, {"type", "velocity"}, {"component", "x"}, {"value", -1000.0}}}};
  s["watchdog"] = {{"min_dt_ratio", 0.0}, {"energy_error", 1.0e6}};
  const std::string m = error_of<grip::NumericalFailure>(s, "invert");
  EXPECT_EQ(m.rfind("element 1 inverted (J = -7.94) at step 1", 0), 0u) << m;
}

TEST(ErrorsRanks, OverlapsOnOneRankAreInputErrorsOnEvery) {
  // the xmax nodes are rank 1's only: two plates on them, a motion of a plate's node, a body's
  grip::Json s = box(4);
  s["constraints"] = {
      {"base", {{"nodes", "bottom"}, {"type", "displacement"}, {"component", "all"}}},
      {"lid", {{"nodes", "top"}, {"type", "rigid_plate"}, {"force", {0, 0, -1.0}}}},
      {"wall", {{"nodes", "xmax"}, {"type", "rigid_plate"}, {"force", {-1.0, 0, 0}}}}};
  EXPECT_EQ(error_of<grip::InputError>(s, "plates"),
            "scene.constraints.wall.nodes: node 14 is also on the rigid plate 'lid' (a node "
            "belongs to one plate)");
  s["constraints"].erase("lid");
  s["constraints"]["lift"] = {
      {"nodes", "xmax"}, {"type", "velocity"}, {"component", "z"}, {"value", 0.1}};
  std::string m = error_of<grip::InputError>(s, "motion");
  EXPECT_EQ(m.rfind("scene.constraints.lift.nodes: node 4 is on the rigid plate 'wall'", 0), 0u)
      << m;
  s["constraints"].erase("lift");
  s["constraints"].erase("wall");
  s["rigid_bodies"] = {{"hub",
                        {{"nodes", "xmax"},
                         {"axis", {0, 1, 0}},
                         {"spin", {{"type", "prescribed"}, {"angular_velocity", 1.0}}}}}};
  m = error_of<grip::InputError>(s, "body");
  EXPECT_EQ(m.rfind("scene.rigid_bodies.hub.nodes: node 4 is also held by "
                    "scene.constraints.base",
                    0),
            0u)
      << m;
}

TEST(ErrorsRanks, ThermalSceneWithARankWithoutNodes) {
  // one element: rank 1 has no node; the frames gather the surface temperature on both ranks
  const int rank = Tpetra::getDefaultComm()->getRank();
  grip::Json s = {
      {"mesh", {{"size", {0.01, 0.01, 0.005}}, {"cells", {1, 1, 1}}}},
      {"damping", {{"mass_proportional", 6000.0}}},
      {"constraints",
       {{"top_plate",
         {{"nodes", "top"},
          {"type", "rigid_plate"},
          {"force", {0, 0, -30.0}},
          {"fixed", {"x", "y"}},
          {"amplitude", {{"type", "smooth_step"}, {"start", 0.0}, {"end", 0.001}}}}}}},
      {"rigid_surfaces",
       {{"road",
         {{"type", "plane"},
          {"velocity", {0.5, 0, 0}},
          {"amplitude", {{"type", "smooth_step"}, {"start", 0.001}, {"end", 0.0015}}}}}}},
      {"contact", {{"slave", {"bottom"}}, {"master", "road"}, {"friction", {{"mu0", 0.6}}}}},
      {"thermal",
       {{"enabled", true}, {"coupling_interval", 1.0e-4}, {"cvode", {{"linear_solver", "spgmr"}}}}},
      {"time", {{"end", 0.003}}},
      {"output", {{"history_interval", 5.0e-5}, {"field_interval", 1.0e-3}}}};
  const grip::Json scene = grip::resolve_scene(s);
  grip::RunOptions serial;
  serial.serial = true;
  serial.output_dir = kDir + "/thermal_serial_" + std::to_string(rank);
  const grip::RunResult one = grip::run_scene(scene, serial);
  grip::RunOptions dist;
  dist.output_dir = kDir + "/thermal_2ranks";
  const grip::RunResult two = grip::run_scene(scene, dist);
  ASSERT_EQ(two.ranks, 2);
  // the same algorithm (spgmr on both) up to the order of the reductions
  for (const char* c : {"max_surface_temperature", "frictional_dissipation", "heat_into_body"}) {
    const double a = one.final_value(c), b = two.final_value(c);
    EXPECT_NEAR(b, a, 1e-9 * std::abs(a)) << c;
  }
}
