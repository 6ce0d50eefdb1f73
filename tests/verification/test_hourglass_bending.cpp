// Hourglass energy in bending with the reduced (1-point, Flanagan-Belytschko) hex8.
//
// Beam 100 x 10 x 10 mm, 20 x 2 x 2 reduced hex8 (cubes of 5 mm), neo-Hookean C10 = 0.5e6,
// K = 50e6, rho = 1100, hourglass_stiffness 0.03. Clamped at `xmin` (all components); the end
// face `xmax` is given a z-displacement of -2 mm (2 % of the length) with a smooth step over
// 50 ms, held to 100 ms, with mass-proportional damping alpha = 300 1/s (about 0.65 of critical
// for the first bending mode, ~37 Hz clamped-pinned), so the beam settles to the static bent
// state (checked: the kinetic energy at the end is < 1e-6 of the internal energy).
//
// Bending is what the hourglass modes of a 1-point element look like (with 2 elements through
// the thickness, the linear variation of the axial strain inside each element is an xi*zeta
// hourglass pattern): the hourglass stiffness carries part of the bending energy. Requirement:
// hourglass_energy / internal_energy < 5 % at the end with the usual 0.03 - i.e. the bending
// stiffness comes from the uniform-strain part, not from the artificial stabilisation.
// (internal_energy = strain + hourglass energy in the history.)
//
// Time step: dt_safety = 0.8. With the default 0.9 (and the default bulk viscosity) this run
// fails the energy watchdog at step ~100 (measured: stable up to 0.87, unstable from 0.88): the
// element estimate L/c_d is not conservative at the free edges/corners of a nearly
// incompressible mesh (an open item of docs/theory.md; see test_stable_step.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "app/simulation.hpp"
#include "tests/support/record.hpp"

namespace {

grip::Json beam_scene() {
  grip::Json s;
  s["title"] = "near-static bending of a reduced-integration beam";
  s["mesh"] = {{"generator", "box"}, {"size", {0.1, 0.01, 0.01}}, {"cells", {20, 2, 2}}};
  s["material"] = {
      {"model", "neo_hookean"}, {"density", 1100.0}, {"C10", 0.5e6}, {"bulk_modulus", 50e6}};
  s["element"] = {{"formulation", "reduced"}, {"hourglass_stiffness", 0.03}};
  s["damping"] = {{"mass_proportional", 300.0}};
  s["constraints"]["root"] = {
      {"nodes", "xmin"}, {"type", "displacement"}, {"component", "all"}, {"value", 0.0}};
  s["constraints"]["tip"] = {
      {"nodes", "xmax"},
      {"type", "displacement"},
      {"component", "z"},
      {"value", -0.002},
      {"amplitude", {{"type", "smooth_step"}, {"start", 0.0}, {"end", 0.05}}}};
  s["time"] = {{"end", 0.1}, {"dt_safety", 0.8}};
  return s;
}

TEST(HourglassBending, HourglassEnergyIsSmallShareOfBendingEnergy) {
  grip::RunOptions o;
  o.write_files = false;
  const grip::RunResult res = grip::run_scene(grip::resolve_scene(beam_scene()), o);
  const double hg = res.final_value("hourglass_energy"), ie = res.final_value("internal_energy"),
               se = res.final_value("strain_energy"), ke = res.final_value("kinetic_energy"),
               R = res.final_value("reaction_tip_z");
  // clamped-pinned Euler-Bernoulli reference for the end force, for information only:
  // F = 3 E I delta / L^3 with E = 9 K G / (3 K + G), G = 2 C10
  const double G = 1e6, K = 50e6, E = 9 * K * G / (3 * K + G), I = 0.01 * std::pow(0.01, 3) / 12;
  const double F_eb = 3 * E * I * 0.002 / std::pow(0.1, 3);
  std::printf(
      "  %d steps, dt %.4g s; end: IE %.5g J (strain %.5g, hourglass %.4g), KE %.3g J; "
      "hourglass/internal = %.3f %%; tip force %.4g N (Euler-Bernoulli %.4g N)\n",
      res.steps, res.dt_initial, ie, se, hg, ke, 100 * hg / ie, R, F_eb);
  ASSERT_GT(ie, 0.0);
  EXPECT_NEAR(ie, se + hg, 1e-12 * ie);
  EXPECT_LT(ke, 1e-6 * ie);  // settled: the comparison is made in the static bent state
  EXPECT_GT(hg, 0.0);        // bending does engage the hourglass modes
  // 5 %: the required bound (measured 2.9 %)
  EXPECT_LT(hg / ie, 0.05);
  const char* hb = "hourglass energy in bending, 20 x 2 x 2 reduced beam";
  grip::test::record(hb, "hourglass / internal energy", hg / ie, 0.05).note("the required bound");
  grip::test::record(hb, "|tip force| / Euler-Bernoulli", std::abs(R) / F_eb, NAN)
      .info()
      .note("2 elements through the thickness");
  EXPECT_LT(res.max_energy_error, 1e-2);
}

}  // namespace
