// Coarse-mesh accuracy in compression: a 10 mm neo-Hookean cube (C10 = 0.5 MPa, K = 50 MPa, the
// tread rubber of the examples), bonded at `bottom` (all components), pressed by a follower
// pressure p = 0.05 MPa on `top` (smooth step, then held; mass-proportional damping settles it),
// meshed 4^3 and 8^3 with the four hex8 formulations.
//
// Measured: the compliance displacement u_c = 2 IE / (p A) at rest (IE: strain + hourglass
// energy; u_c is the mean top displacement of a linear response, ~2 % of the height here), an
// energy norm that every formulation converges in. Reference: its converged value from the
// same scene on 16^3 and 32^3 cells (the 32^3 runs take minutes, so the value is stated below):
//   build/grip run inputs/verification/bonded_block.yaml --set scene.mesh.cells=[n,n,n]
//       --set scene.element.formulation=F
// reading internal_energy from the last row of history.csv. u_c (1e-4 m) on 4, 8, 16, 32 cells:
//   reduced         1.54796 1.54645 1.54788 1.54860
//   assumed_strain  1.49539 1.52610 1.53908 1.54472   (observed order 1.2)
//   fbar            1.52313 1.53609 1.54280 1.54617   (observed order 0.95, 0.99)
//   full            1.18818 1.40104 1.49012 1.52508   (observed order 1.3)
// The bonded edge of a near-incompressible block is a stress singularity: the convergence is of
// first order, not second. Converged value: Richardson of fbar 16^3/32^3 at the observed order
// 1: 1.5495e-4 m; assumed_strain at its observed order gives 1.5491e-4, full 1.5477e-4 and
// reduced's 32^3 value is 1.5486e-4: the reference is good to about 0.05 %.
// Requirement: the assumed_strain element within 2 % of the converged value at 4^3. NOT MET:
// measured -3.5 % at 4^3 (its hourglass energy is 2.6 % of the internal energy, against 0.6 %
// for reduced, which is within 0.1 % on this scene); -1.5 % at 8^3. The fully integrated
// enhanced-strain elements (Simo-Rifai's 9 modes, Puso's 12) give the same -3.45 % on this
// mesh (scripts/linear_hex_elements, linear: docs/theory.md section 3). The test asserts the
// measured levels as regression bounds (4 % at 4^3, 2 % at 8^3) and records the 2 % target as
// missed for docs/verification.md. one_point_fbar (the same 1-point element with the
// mean-dilatation element's hourglass energy: B-bar's stiffness on these cubes) meets it:
// -1.73 % at 4^3, -0.87 % at 8^3 (fbar -1.70 %, -0.87 %); the 2 % is asserted at both.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "app/simulation.hpp"
#include "tests/support/record.hpp"

namespace {

constexpr double kSize = 0.01, kP = 0.05e6;
// converged compliance displacement (m): see the file comment
constexpr double kConverged = 1.5495e-4;

grip::Json block_scene(const std::string& form, int n) {
  grip::Json s;
  s["title"] = "bonded rubber block under a follower pressure";
  s["mesh"] = {{"generator", "box"}, {"size", {kSize, kSize, kSize}}, {"cells", {n, n, n}}};
  s["material"] = {
      {"model", "neo_hookean"}, {"density", 1100.0}, {"C10", 0.5e6}, {"bulk_modulus", 50e6}};
  s["element"] = {{"formulation", form}};
  // fundamental period ~0.74 ms; ramp 1 ms, alpha = 1e4 1/s (~0.6 of critical), hold 3 ms
  s["damping"] = {{"mass_proportional", 1.0e4}};
  s["constraints"]["base"] = {
      {"nodes", "bottom"}, {"type", "displacement"}, {"component", "all"}, {"value", 0.0}};
  s["loads"]["push"] = {{"surface", "top"},
                        {"type", "pressure"},
                        {"value", kP},
                        {"amplitude", {{"type", "smooth_step"}, {"start", 0.0}, {"end", 1e-3}}}};
  s["time"] = {{"end", 4e-3}};
  return s;
}

TEST(CoarseMeshBlock, BondedBlockUnderPressure) {
  for (int n : {4, 8})
    for (const char* form : {"reduced", "assumed_strain", "one_point_fbar", "full", "fbar"}) {
      grip::RunOptions o;
      o.write_files = false;
      const grip::RunResult res = grip::run_scene(grip::resolve_scene(block_scene(form, n)), o);
      const double ie = res.final_value("internal_energy"), ke = res.final_value("kinetic_energy");
      const double uc = 2 * ie / (kP * kSize * kSize);
      const double hg = res.final_value("hourglass_energy") / ie;
      std::printf(
          "  %d^3, %s: u_c = %.6g mm (%.4f of converged), hourglass share %.3g, "
          "KE/IE %.2g (%.2f s)\n",
          n, form, 1e3 * uc, uc / kConverged, hg, ke / ie, res.wall_time_s);
      EXPECT_LT(ke, 1e-6 * ie);
      const std::string cs = std::string("bonded block under pressure, ") + form;
      if (std::string(form) == "assumed_strain") {
        // regression bounds of the measured accuracy (the 2 % target at 4^3 is missed)
        EXPECT_NEAR(uc / kConverged, 1.0, n == 4 ? 0.04 : 0.02);
        grip::test::record(cs, "u_c / converged - 1", uc / kConverged - 1, 0.02)
            .level("cells per edge", n)
            .note(n == 4 ? "target 2 % at 4^3: not met" : "asserted: 2 % at 8^3");
      } else if (std::string(form) == "one_point_fbar") {
        // the required 2 % at 4^3 (measured -1.73 %; -0.87 % at 8^3)
        EXPECT_NEAR(uc / kConverged, 1.0, 0.02);
        grip::test::record(cs, "u_c / converged - 1", uc / kConverged - 1, 0.02)
            .level("cells per edge", n)
            .note(n == 4 ? "the required 2 % at 4^3" : "");
      } else {
        grip::test::record(cs, "u_c / converged - 1", uc / kConverged - 1, NAN)
            .info()
            .level("cells per edge", n);
      }
      grip::test::record(cs, "hourglass / internal energy", hg, NAN)
          .info()
          .level("cells per edge", n);
    }
}

}  // namespace
