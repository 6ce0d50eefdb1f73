// Stability report: the measured critical time step of the assembled mesh
// against grip's estimate, for several meshes, materials and formulations.
//
// Critical step. Central differences are stable for omega_max dt <= 2, omega_max^2 the largest
// eigenvalue of M^-1 K (lumped M, K the tangent stiffness at the reference state with the
// constraints of the mesh). omega_max is measured by power iteration with the Rayleigh
// quotient, K u applied as the element block's own internal force at displacements of 1e-9 of
// the mesh size (linear to ~1e-9 for the hyperelastic models), as in test_stable_step.cpp.
// The Rayleigh quotient rises monotonically to omega_max^2: the iteration is run until it
// changes by less than 1e-7 over 500 iterations (at most 10000 iterations; the last relative
// change is recorded with the case), so dt_crit = 2/omega is an upper bound of the true one and
// estimate / dt_crit a lower bound of the true ratio, converged to that change.
//
// Estimate. grip's step is dt_safety * min_e dt_e with dt_e = 0.8 L_e / c_d (kStepMargin 0.8,
// element_block.cpp; no bulk viscosity here, b1 = b2 = 0, so that the estimate is that of the
// undamped system the power iteration measures). The margin the code keeps is
//   estimate / dt_crit  (< 1: the estimate is below the critical step),
// and the step of a run with the default dt_safety 0.9 is 0.9 of the estimate.
//
// Cases: bottom fixed, everything else free (free corners and edges carry less mass: the
// critical case), reduced, full and fbar:
//   - uniform mesh of cubes, 6^3, linear elastic nu = 0.3;
//   - graded mesh, 6^3, cells 4 x finer at the bottom than at the top in every direction;
//   - elongated elements, 6^3 cells of aspect 4 (4h x h x h);
//   - neo-Hookean rubber, 4^3 cubes, K/G = 50 and K/G = 500.
// Requirement: estimate / dt_crit < 1 in every case (the default dt_safety 0.9 then adds its
// 10 %). The measured margins are in docs/verification.md.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "mesh/mesh.hpp"
#include "physics/element_block.hpp"
#include "tests/support/power_iteration.hpp"
#include "tests/support/record.hpp"

namespace {

struct Case {
  std::string name;
  grip::Mesh mesh;
  grip::Material material;
  double h;  ///< a length of the mesh, for the size of the probing displacement
};

const char* form_name(grip::Formulation f) {
  return f == grip::Formulation::Reduced ? "reduced"
         : f == grip::Formulation::Full  ? "full"
                                         : "fbar";
}

struct Measured {
  double dt_crit, estimate;
  int iterations;
  double change;  ///< relative change of omega^2 over the last 500 iterations
};

// omega_max of M^-1 K by power iteration (see the file comment), and grip's estimate.
Measured measure(const Case& c, grip::Formulation form) {
  grip::ElementParams p;
  p.formulation = form;
  p.density = 1100.0;
  p.bv_linear = p.bv_quadratic = 0.0;
  const grip::ElementBlock block(c.mesh.hex, c.mesh.x0.data(), c.material, p);
  const int n = c.mesh.num_nodes();
  std::vector<double> mass(n, 0.0);
  block.add_lumped_mass(mass.data());
  std::vector<char> fixed(3 * n, 0);
  for (int a : c.mesh.node_sets.at("bottom"))
    fixed[3 * a] = fixed[3 * a + 1] = fixed[3 * a + 2] = 1;
  const grip::test::PowerIteration pi =
      grip::test::omega_max_squared(block, mass, fixed, 1e-9 * c.h, 10000, 1e-7);
  const std::vector<double> dt = block.reference_stable_steps();
  return {2.0 / std::sqrt(pi.lambda), *std::min_element(dt.begin(), dt.end()), pi.iterations,
          pi.change};
}

std::vector<Case> cases() {
  const double h = 1e-3;
  const grip::LinearElastic steel_like{1e7, 0.3};
  std::vector<Case> cs;
  cs.push_back({"uniform cubes 6^3, linear elastic nu = 0.3",
                grip::make_box({6 * h, 6 * h, 6 * h}, {6, 6, 6}), steel_like, h});
  cs.push_back({"graded 6^3 (ratio 4 in x, y, z), linear elastic nu = 0.3",
                grip::make_box({6 * h, 6 * h, 6 * h}, {6, 6, 6}, {4.0, 4.0, 4.0}), steel_like, h});
  cs.push_back({"elongated 6^3, aspect 4, linear elastic nu = 0.3",
                grip::make_box({24 * h, 6 * h, 6 * h}, {6, 6, 6}), steel_like, h});
  cs.push_back({"uniform cubes 4^3, neo-Hookean K/G = 50",
                grip::make_box({4 * h, 4 * h, 4 * h}, {4, 4, 4}), grip::NeoHookean{0.5e6, 50e6},
                h});
  cs.push_back({"uniform cubes 4^3, neo-Hookean K/G = 500",
                grip::make_box({4 * h, 4 * h, 4 * h}, {4, 4, 4}), grip::NeoHookean{0.5e6, 500e6},
                h});
  return cs;
}

TEST(CriticalStep, EstimateIsBelowTheMeasuredCriticalStep) {
  const auto wall0 = std::chrono::steady_clock::now();
  for (const Case& c : cases()) {
    for (auto form :
         {grip::Formulation::Reduced, grip::Formulation::Full, grip::Formulation::Fbar}) {
      const Measured m = measure(c, form);
      const double margin = m.estimate / m.dt_crit;
      std::printf(
          "%-58s %-7s dt_crit %.4e s, estimate %.4e s, estimate/dt_crit %.4f (%d it, "
          "change %.1e)\n",
          c.name.c_str(), form_name(form), m.dt_crit, m.estimate, margin, m.iterations, m.change);
      EXPECT_LT(margin, 1.0) << c.name << " " << form_name(form);
      const std::string name = c.name + ", " + form_name(form);
      grip::test::record("critical step, " + name, "estimate / dt_crit", margin, 1.0)
          .value("dt_crit", m.dt_crit)
          .value("estimate", m.estimate)
          .value("iterations", m.iterations)
          .value("last change of omega^2", m.change)
          .value("default step / dt_crit", 0.9 * margin)
          .note("stability");
    }
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  std::printf("wall %.2f s\n", wall);
}

}  // namespace
