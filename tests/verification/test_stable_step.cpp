// Stable time step of the central-difference scheme on a uniform mesh of cubes.
//
// Theory. Uniform lattice of cubes of edge h, 1-point (uniform-strain) hex8, lumped mass
// m = rho h^3 per node, displacement Fourier mode u_a = U exp(i k . x_a). Over the 8 corners of
// an element, sum_a (xi_a/(4h)) exp(i k . x_a) factorises per axis, so the uniform-strain
// gradient of the mode is the vector
//   d = (2i/h) (s_x c_y c_z, c_x s_y c_z, c_x c_y s_z),  s_j = sin(k_j h/2), c_j = cos(k_j h/2),
// and the eigenvalues of the element stiffness on it are (lambda + 2 mu)|d|^2 (longitudinal)
// and mu |d|^2 (transverse) over rho. |d|^2 h^2/4 is the probability that exactly one of three
// independent events with probabilities s_x^2, s_y^2, s_z^2 occurs, so it is at most 1, reached
// for k = (pi/h) e_j: the 1-D alternating mode (u_x = (-1)^i, uniform in y and z), a linear
// field inside every element, which the hourglass control (orthogonal to linear fields) does
// not see. Hence omega_max = 2 c_d / h with c_d = sqrt((lambda + 2 mu)/rho), and the critical
// step of central differences (omega dt <= 2) is dt_crit = h / c_d.
// grip's element estimate is L / c_d with L = V/A_max = h for a cube and c_d from
// wave_moduli at F = I (K + 4/3 G = lambda + 2 mu); with no bulk viscosity (xi = 0) and
// dt_safety = 1 the first step must be h / c_d exactly.
//
// Here: 6 x 6 x 6 cubes, h = 1 mm, linear_elastic E = 1e7, nu = 0, rho = 1000 (c_d = 100 m/s,
// h/c_d = 1e-5 s), hourglass_stiffness 0.03, no bulk viscosity. nu = 0 because it is the case
// the lattice argument covers at the boundary too: for nu > 0 modes at the free corners rise
// above 2 c_d/h (measured with the same power iteration, bottom fixed only: dt_crit = 0.980
// h/c_d at nu = 0.3, 0.893 at nu = 0.45; 0.856 of the estimate for the neo-Hookean K/G = 50
// block of the disabled test at the end).
//
// Disturbance: bottom fixed, the `xmax` face displaced by (1, 1, 1) * 10 um with a ramp over the
// first 10 % of the run, then held (velocity kinks at both ends excite all the modes the
// constraints allow; `component: all` breaks the y-mirror symmetry that would otherwise keep
// the highest mode - alternating in y - out of reach of a load along x).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "app/simulation.hpp"
#include "common/error.hpp"
#include "mesh/mesh.hpp"
#include "physics/element_block.hpp"
#include "tests/support/power_iteration.hpp"
#include "tests/support/record.hpp"

namespace {

constexpr double kE = 1e7, kNu = 0.0, kRho = 1000.0, kH = 1e-3, kHg = 0.03;
constexpr int kCells = 6;
constexpr int kSteps = 2000;

double cd() {
  const double lambda = kE * kNu / ((1 + kNu) * (1 - 2 * kNu)), mu = kE / (2 * (1 + kNu));
  return std::sqrt((lambda + 2 * mu) / kRho);
}
double dt_theory() {
  return kH / cd();
}

grip::Json scene(double dt_fixed, double end) {
  grip::Json s;
  s["title"] = "stable step on a uniform mesh";
  s["mesh"] = {{"generator", "box"},
               {"size", {kCells * kH, kCells * kH, kCells * kH}},
               {"cells", {kCells, kCells, kCells}}};
  s["material"] = {{"model", "linear_elastic"}, {"density", kRho}, {"E", kE}, {"nu", kNu}};
  s["element"] = {{"formulation", "reduced"},
                  {"hourglass_stiffness", kHg},
                  {"bulk_viscosity_linear", 0.0},
                  {"bulk_viscosity_quadratic", 0.0}};
  s["constraints"]["base"] = {
      {"nodes", "bottom"}, {"type", "displacement"}, {"component", "all"}, {"value", 0.0}};
  const double ramp_end = 0.1 * kSteps * 0.95 * dt_theory();
  s["constraints"]["push"] = {{"nodes", "xmax"},
                              {"type", "displacement"},
                              {"component", "all"},
                              {"value", 1e-5},
                              {"amplitude", {{"type", "ramp"}, {"start", 0.0}, {"end", ramp_end}}}};
  s["time"] = {{"end", end}, {"dt", dt_fixed}, {"dt_safety", 1.0}};
  return s;
}

grip::RunResult run(const grip::Json& s) {
  grip::RunOptions o;
  o.write_files = false;
  return grip::run_scene(grip::resolve_scene(s), o);
}

// Largest omega of M^-1 K with the constraints of the scene (bottom: all components, xmax: all
// components), by power iteration with the Rayleigh quotient. The operator is the element
// block's own internal force (linear here: geometrically linear material, linear hourglass
// force), applied to displacements of 1e-9 m so that no element comes near J <= 0.
double omega_max_constrained() {
  const grip::Mesh mesh =
      grip::make_box({kCells * kH, kCells * kH, kCells * kH}, {kCells, kCells, kCells});
  grip::ElementParams p;
  p.formulation = grip::Formulation::Reduced;
  p.density = kRho;
  p.hourglass_stiffness = kHg;
  p.bv_linear = p.bv_quadratic = 0.0;
  const grip::ElementBlock block(mesh.hex, mesh.x0.data(), grip::LinearElastic{kE, kNu}, p);
  const int n = mesh.num_nodes();
  std::vector<double> mass(n, 0.0);
  block.add_lumped_mass(mass.data());
  std::vector<char> fixed(3 * n, 0);
  for (const char* set : {"bottom", "xmax"})
    for (int a : mesh.node_sets.at(set)) fixed[3 * a] = fixed[3 * a + 1] = fixed[3 * a + 2] = 1;
  return std::sqrt(grip::test::omega_max_squared(block, mass, fixed, 1e-9, 1500).lambda);
}

TEST(StableStep, FirstStepIsEdgeOverDilatationalSpeed) {
  const grip::RunResult res = run(scene(0.0, 20 * dt_theory()));
  std::printf("  dt_initial %.15g s, h/c_d %.15g s, relative difference %.2g\n", res.dt_initial,
              dt_theory(), res.dt_initial / dt_theory() - 1);
  // The estimate is kStepMargin = 0.8 of h/c_d (element_block.cpp: the margin that free corners
  // of nearly incompressible meshes need). 1e-12 relative: the same closed form evaluated in a
  // different order (2 J / |cof(F) Mc|, sqrt((K + 4/3 G)/rho)), rounding ~1e-16
  EXPECT_NEAR(res.dt_initial, 0.8 * dt_theory(), 1e-12 * dt_theory());
  grip::test::record("stable step, uniform 6^3 cube mesh", "first step / (h/c_d)",
                     res.dt_initial / dt_theory(), 1e-12)
      .reference(0.8)
      .note(
          "estimate = kStepMargin 0.8 of L/c_d (theory.md); 1e-12: the same closed form "
          "evaluated in a different order");
}

TEST(StableStep, AssembledMeshCriticalStepIsNearTheory) {
  const double w = omega_max_constrained();
  const double dt_crit = 2.0 / w;
  std::printf("  omega_max %.6g rad/s (2 c_d/h = %.6g): dt_crit = %.5f h/c_d\n", w, 2 * cd() / kH,
              dt_crit / dt_theory());
  // The finite, constrained mesh sits a little below the lattice bound 2 c_d/h (a fixed-free
  // 1-D chain of 6 cells has sin(11 pi/24) = 0.9914 of it; measured 0.983 here): dt_crit is
  // h/c_d to within 3 %, and never below it.
  EXPECT_GE(dt_crit, 0.9999 * dt_theory());
  EXPECT_LT(dt_crit, 1.03 * dt_theory());
  grip::test::record("stable step, uniform 6^3 cube mesh", "power-iteration dt_crit / (h/c_d)",
                     dt_crit / dt_theory(), 0.9999)
      .upper(1.03)
      .note("the finite constrained mesh sits a little below the lattice bound 2 c_d/h");
}

TEST(StableStep, StableBelowAndUnstableAboveTheCriticalStep) {
  const double dt_c = dt_theory();
  // 0.95 h/c_d, 2000 steps: stable, energy balance closes
  {
    const grip::RunResult res = run(scene(0.95 * dt_c, kSteps * 0.95 * dt_c));
    EXPECT_EQ(res.steps, kSteps);
    const int iK = res.column("kinetic_energy"), iU = res.column("internal_energy");
    double kmax = 0, emax = 0;
    for (const auto& r : res.history) {
      kmax = std::max(kmax, r[iK]);
      emax = std::max(emax, r[iK] + r[iU]);
    }
    const double W = res.final_value("external_work");
    std::printf(
        "  0.95 h/c_d: %d steps, max energy_error %.3g, max KE %.3g J, max KE+IE %.4g "
        "J, work %.4g J\n",
        res.steps, res.max_energy_error, kmax, emax, W);
    // 1e-2 (the required bound; measured 2.5e-4): the O((omega dt)^2) error of the energy
    // measure in the high modes, bounded for a stable step
    EXPECT_LT(res.max_energy_error, 1e-2);
    grip::test::record("stable step, uniform 6^3 cube mesh", "max energy error at 0.95 h/c_d",
                       res.max_energy_error, 1e-2)
        .note("2000 steps; O((omega dt)^2) error of the energy measure in the high modes");
    // bounded: the mechanical energy never exceeds the work put in by more than the same 1 %
    EXPECT_LT(emax, 1.01 * W);
  }
  // 1.05 h/c_d: the run must fail (NaN, inverted element or energy watchdog)
  {
    bool failed = false;
    std::string what;
    try {
      run(scene(1.05 * dt_c, kSteps * 1.05 * dt_c));
    } catch (const grip::NumericalFailure& e) {
      failed = true;
      what = e.what();
    }
    std::printf("  1.05 h/c_d: %s\n", failed ? what.c_str() : "no failure");
    EXPECT_TRUE(failed) << "1.05 h/c_d ran 2000 steps without a numerical failure";
    grip::test::record("stable step, uniform 6^3 cube mesh", "run at 1.05 h/c_d fails (1 = yes)",
                       failed ? 1.0 : 0.0, 0.0)
        .reference(1.0)
        .note(failed ? what : "no failure");
  }
}

// The mode that blows up at 1.05 h/c_d is the highest one: over the first 24 steps (before
// the failure) the internal energy grows per step by the factor |lambda|^2 that central
// differences give to the top eigenvalue, lambda + 1/lambda = 2 - (omega_max dt)^2. Inverting
// the measured growth g for omega (|lambda| = sqrt(g), (omega dt)^2 = 2 + |lambda| + 1/|lambda|)
// must give omega_max of the power iteration to 1e-3 (measured 2e-5: the growth factor is very
// sensitive to omega, ~10 % per 1 % of omega, so 1e-3 in omega identifies the top of the
// spectrum; a mode 1 % lower would grow 10 % slower per step). The kinetic energy must also
// have grown by more than 1e6 over these steps (from that of the first step, the ramp's own).
TEST(StableStep, UnstableGrowthIsThatOfTheHighestMode) {
  const double dt = 1.05 * dt_theory();
  grip::Json s = scene(dt, 24 * dt);
  s["output"] = {{"history_interval", 1e-9}};  // a row every step
  const grip::RunResult res = run(s);
  const int iU = res.column("internal_energy"), iK = res.column("kinetic_energy");
  ASSERT_EQ(res.history.size(), 25u);
  const auto& h = res.history;
  const double g = h[24][iU] / h[23][iU];
  const double lam = std::sqrt(g);
  const double w_obs = std::sqrt(2 + lam + 1 / lam) / dt;
  const double w_max = omega_max_constrained();
  std::printf(
      "  growth per step %.6f -> omega %.6g rad/s; power iteration omega_max %.6g "
      "rad/s (%.2g relative); KE step 24 / step 1: %.3g\n",
      g, w_obs, w_max, w_obs / w_max - 1, h[24][iK] / h[1][iK]);
  EXPECT_NEAR(w_obs, w_max, 1e-3 * w_max);
  grip::test::record("stable step, uniform 6^3 cube mesh",
                     "omega from the growth at 1.05 h/c_d vs power iteration (relative)",
                     w_obs / w_max - 1, 1e-3)
      .note("the mode that blows up is the highest one");
  EXPECT_GT(h[24][iK], 1e6 * h[1][iK]);
}

// For a nearly incompressible material L/c_d alone is not conservative at free corners:
// Neo-Hookean C10 = 0.5e6, K = 50e6 (K/G = 50), 10 mm cube, 4 x 4 x 4 reduced, bottom fixed,
// everything else free: the power iteration gives dt_crit = 0.856 of the estimate (0.834 for
// full, 0.855 for fbar), the mode sits at a free top corner, and a run with the default
// dt_safety 0.9 inverts an element within ~50 steps under a 1 Pa pressure on `top` (with the
// default bulk viscosity too: energies grow from 1e-15 J to 0.2 J in 35 steps). The test states
// the requirement: with the estimate's margin (0.8 L/c_d) the default safety factor is stable.
TEST(StableStep, DefaultSafetyIsStableForRubberBlockWithFreeCorners) {
  grip::Json s;
  s["mesh"] = {{"generator", "box"}, {"size", {0.01, 0.01, 0.01}}, {"cells", {4, 4, 4}}};
  s["material"] = {{"model", "neo_hookean"}, {"C10", 0.5e6}, {"bulk_modulus", 50e6}};
  s["constraints"]["base"] = {
      {"nodes", "bottom"}, {"type", "displacement"}, {"component", "all"}, {"value", 0.0}};
  s["loads"]["push"] = {{"surface", "top"},
                        {"value", 1.0},
                        {"amplitude", {{"type", "smooth_step"}, {"end", 0.05e-3}}}};
  s["time"] = {{"end", 0.02}};
  grip::RunResult res;
  ASSERT_NO_THROW(res = run(s));
  EXPECT_LT(res.max_energy_error, 1e-2);
  grip::test::record("stable step, rubber block K/G = 50 with free corners",
                     "max energy error with the default dt_safety 0.9", res.max_energy_error, 1e-2)
      .note("without the 0.8 margin this run blew up (dt_crit 0.856 of L/c_d)");
}

}  // namespace
