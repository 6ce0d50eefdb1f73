// Membranes with cord layers in a run: a thin rubber tube with hoop cords inflated by a follower
// pressure p (tests/support/tube_scene.hpp). At rest the cords carry the pressure: the hoop
// force per length is N = p r (r the current radius), and for the cords' Green strain
// E = (lambda^2 - 1) / 2 with S = k E, N = S lambda and lambda = r / R, so S = p R. The mesh's
// inner surface is a polygon of n facets: the pressure on a facet pushes along its normal, at
// pi / n to the radius of its nodes, so that the polygon's exact answer is S = p R cos(pi / n)
// (1.2e-3 below p R for n = 64: the faceting error, second order in 1 / n). Measured: S from
// the cords' stored energy W = k E^2 / 2 A0 (the history column membrane_energy_hoop, A0 the
// area of the facets).
// Requirements: S within 1 % of p R; S within 1e-4 of the polygon's p R cos(pi / n) (what is
// left is the rubber's share of the hoop force, ~1.5e-5, and the settling: KE/IE < 1e-6); the
// energy balance closes (energy_error below 1e-3: the work of the pressure goes into the cords,
// the rubber and the damping).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "app/simulation.hpp"
#include "tests/support/record.hpp"
#include "tests/support/tube_scene.hpp"

namespace {

TEST(MembraneCylinder, HoopForceOfAnInflatedTubeIsPR) {
  grip::test::Tube tb;
  const std::string mesh =
      (std::filesystem::temp_directory_path() / "grip_membrane_tube.msh").string();
  grip::test::write_tube_mesh(tb, mesh);
  grip::RunOptions o;
  o.write_files = false;
  const grip::RunResult res =
      grip::run_scene(grip::resolve_scene(grip::test::tube_scene(tb, mesh)), o);
  const double W = res.final_value("membrane_energy_hoop");
  const double A0 = tb.around * 2 * tb.R * std::sin(M_PI / tb.around) * tb.h;
  const double E = std::sqrt(2 * W / (tb.k * A0));
  const double S = tb.k * E;
  const double ratio = S / (tb.p * tb.R);
  const double ie = res.final_value("internal_energy"), ke = res.final_value("kinetic_energy");
  std::printf(
      "  S / (p R) = %.7f, cord strain %.4g, KE/IE %.2g, max energy error %.3g, %d steps, "
      "dt %.3g s\n",
      ratio, E, ke / ie, res.max_energy_error, res.steps, res.dt_initial);
  EXPECT_LT(ke, 1e-6 * ie);
  EXPECT_NEAR(ratio, 1.0, 0.01);
  const double polygon = ratio / std::cos(M_PI / tb.around);
  std::printf("  S / (p R cos(pi / n)) = %.7f\n", polygon);
  EXPECT_NEAR(polygon, 1.0, 1e-4);
  EXPECT_LT(res.max_energy_error, 1e-3);
  grip::test::record("inflated tube with hoop cords", "S / (p R) - 1", ratio - 1, 0.01)
      .note("hoop force per length p r");
  grip::test::record("inflated tube with hoop cords", "S / (p R cos(pi / n)) - 1", polygon - 1,
                     1e-4)
      .note("the polygon of the mesh");
  grip::test::record("inflated tube with hoop cords", "max energy error", res.max_energy_error,
                     1e-3);
}

}  // namespace
