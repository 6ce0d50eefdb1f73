// Mass scaling of the membranes (time.mass_scaling_dt) on the uniform box with cords on its top
// (tests/support/membrane_box_scene.hpp: the closed forms of the cords' Gershgorin step and of
// the added mass).
// Requirements:
// - without the key: no added mass, the step dt_safety hx sqrt((rho hz / 2 + mu) / k);
// - with a target above that step: the run's step equals the target (first and largest step),
//   the added mass equals N_q hx hy (k T^2 / hx^2 - rho hz / 2 - mu), T = target / dt_safety;
// - a target below the cords' step adds nothing and leaves the step as it was;
// - summary.json's added_mass_kg is that mass, and grip.log says it with the 45 top nodes;
// - the added mass is inertia: the kinetic energy at t = 0 is 1/2 (M + added) v^2, and the
//   energy balance closes while the pressure deforms the box (energy_error below 1e-4).
// Tolerances: 1e-12 relative for the step and the masses (closed forms evaluated in double; the
// sums over a few dozen nodes and quads lose a few ulps); the energy error is that of the
// central-difference step (measured 3.0e-5 and 3.4e-5 here, 2e-5 without scaling), 1e-4: not
// room for a mass missing from the kinetic energy (the added mass is 4.3x the box's at 4 us).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "app/simulation.hpp"
#include "tests/support/membrane_box_scene.hpp"

namespace {

grip::RunResult run(const grip::test::MembraneBox& b, double target) {
  grip::RunOptions o;
  o.write_files = false;
  return grip::run_scene(grip::resolve_scene(grip::test::membrane_box_scene(b, target)), o);
}

double ke0(const grip::RunResult& r) {
  return r.history.front().at(r.column("kinetic_energy"));
}

TEST(MembraneMassScaling, WithoutTheKeyTheStepIsTheCordsGershgorinStep) {
  const grip::test::MembraneBox b;
  const grip::RunResult r = run(b, 0.0);
  std::printf("  dt %.9g s (closed form %.9g s), KE(0) %.6g J\n", r.dt_initial,
              b.safety * b.dt_cords(), ke0(r));
  EXPECT_EQ(r.added_mass, 0.0);
  EXPECT_NEAR(r.dt_initial / (b.safety * b.dt_cords()), 1.0, 1e-12);
  EXPECT_NEAR(ke0(r) / (0.5 * b.mass() * b.v * b.v), 1.0, 1e-12);
  EXPECT_LT(r.max_energy_error, 1e-4);
}

TEST(MembraneMassScaling, StepEqualsTargetAndAddedMassIsTheClosedForm) {
  const grip::test::MembraneBox b;
  for (const double target : {3.0e-6, 4.0e-6}) {
    const double T = target / b.safety;
    ASSERT_GT(T, b.dt_cords());  // the cords set the step before scaling
    const grip::RunResult r = run(b, target);
    const double added = b.added_mass(T);
    std::printf(
        "  target %.3g s: dt %.12g s (first) %.12g s (max), added %.9g kg (closed form %.9g kg, "
        "%.0f %% of %.4g kg), KE(0) / (1/2 (M + added) v^2) - 1 = %.2g, max energy error %.3g, "
        "%d steps\n",
        target, r.dt_initial, r.dt_max, r.added_mass, added, 100 * added / b.mass(), b.mass(),
        ke0(r) / (0.5 * (b.mass() + added) * b.v * b.v) - 1, r.max_energy_error, r.steps);
    EXPECT_NEAR(r.dt_initial / target, 1.0, 1e-12);
    EXPECT_NEAR(r.dt_max / target, 1.0, 1e-12);
    EXPECT_NEAR(r.added_mass / added, 1.0, 1e-12);
    EXPECT_NEAR(ke0(r) / (0.5 * (b.mass() + added) * b.v * b.v), 1.0, 1e-12);
    EXPECT_LT(r.max_energy_error, 1e-4);
    EXPECT_GT(r.final_value("membrane_energy_cords"), 0.0);  // the cords are loaded
  }
}

TEST(MembraneMassScaling, TargetBelowTheCordsStepAddsNothing) {
  const grip::test::MembraneBox b;
  const double target = 0.8 * b.safety * b.dt_cords();
  const grip::RunResult r = run(b, target);
  EXPECT_EQ(r.added_mass, 0.0);
  EXPECT_NEAR(r.dt_initial / (b.safety * b.dt_cords()), 1.0, 1e-12);
}

TEST(MembraneMassScaling, SummaryAndLogReportTheAddedMass) {
  const grip::test::MembraneBox b;
  const double target = 4.0e-6;
  grip::RunOptions o;
  o.output_dir = std::string(GRIP_BINARY_DIR) + "/test_tmp/membrane_mass_scaling";
  std::filesystem::remove_all(o.output_dir);
  grip::run_scene(grip::resolve_scene(grip::test::membrane_box_scene(b, target)), o);
  std::ifstream in(o.output_dir + "/summary.json");
  ASSERT_TRUE(in.good());
  const auto s = grip::Json::parse(in);
  EXPECT_NEAR(s.at("added_mass_kg").get<double>() / b.added_mass(target / b.safety), 1.0, 1e-12);
  std::ifstream log(o.output_dir + "/grip.log");
  std::stringstream text;
  text << log.rdbuf();
  const std::string line = "kg at 45 membrane nodes";  // (8 + 1) x (4 + 1) top nodes
  EXPECT_NE(text.str().find("mass scaling to a step of 4e-06 s"), std::string::npos);
  EXPECT_NE(text.str().find(line), std::string::npos) << text.str();
}

}  // namespace
