// The batched element loops of `reduced` and `assumed_strain` (physics/element_block.cpp,
// docs/performance.md) against the per-element scalar loop they replace, on the same
// ElementBlock: every nodal force, the stable step and the element that sets it, the
// bulk-viscosity dissipation rate, the strain and hourglass energies and the inverted-element
// report.
//
// Mesh: a 5 x 3 x 3 box (45 elements: a partial last batch for batch widths 2, 4 and 8) with
// every node moved by up to 15 % of a cell (distorted elements: B, gamma and the element axes
// differ per element and per lane). Deformation: a homogeneous stretch of volume ratio J plus
// random nodal displacements (1 % of a cell) and velocities (0.1-1 m/s), for J = 1.01, 0.3 and
// 3 (J^-2/3 from the range-reduced polynomial), 0.12 and 6 (outside it: the libm cube root) and
// for the three materials that run batched.
//
// Tolerances, relative (forces: to the largest nodal force): 1e-13 for the forces, the stable
// step, the dissipation and the inverted element's J, 1e-12 for the energies; the inverted
// element itself must be the same. The two loops perform the same operations in
// the same order per element; what differs is the contraction of a multiply and an add into one
// fused multiply-add and J^-2/3 (within 2 ulp). Measured: at most 8e-16 for the forces, 5e-16
// for the stable step and the dissipation, 2.4e-14 for the strain energy (the cancellation in
// I1 J^-2/3 - 3 at J = 1.01), 9 ulp (5e-15) for the inverted element's J. A lane mixed up, a
// padding lane scattered or an element skipped gives differences of order 1.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "mesh/mesh.hpp"
#include "physics/element_block.hpp"

namespace {

struct Lcg {  // deterministic uniform numbers in [-1, 1]
  uint64_t s = 12345;
  double operator()() {
    s = s * 6364136223846793005ULL + 1442695040888963407ULL;
    return double(s >> 11) / double(1ULL << 52) - 1.0;
  }
};

struct Run {
  std::vector<double> f;
  grip::ElementStepResult r;
};

Run run(const grip::ElementBlock& b, const std::vector<double>& u, const std::vector<double>& v) {
  Run out;
  out.f.assign(u.size(), 0.0);
  out.r = b.internal_forces(u.data(), v.data(), out.f.data(), true);
  return out;
}

double rel(double a, double b) {
  return std::abs(a - b) / std::max(std::abs(b), 1e-300);
}

void compare(grip::Formulation form, const grip::Material& mat, double J, bool invert_one) {
  const double h = 1e-3;
  grip::Mesh mesh = grip::make_box({5 * h, 3 * h, 3 * h}, {5, 3, 3});
  Lcg rnd;
  for (double& x : mesh.x0) x += 0.15 * h * rnd();
  const int nn = int(mesh.x0.size() / 3);
  std::vector<double> u(3 * size_t(nn)), v(3 * size_t(nn));
  const double s = std::cbrt(J) - 1.0;
  for (int n = 0; n < nn; ++n)
    for (int i = 0; i < 3; ++i) {
      u[3 * n + i] = s * mesh.x0[3 * n + i] + 0.01 * h * rnd();
      v[3 * n + i] = 0.55 + 0.45 * rnd();
    }
  if (invert_one)  // element 22's top face pushed through its bottom face (inverts 17 first)
    for (int a = 4; a < 8; ++a) u[3 * mesh.hex[22][a] + 2] -= 2.5 * h;
  grip::ElementParams p;
  p.formulation = form;
  grip::ElementBlock blk(mesh.hex, mesh.x0.data(), mat, p);
  const Run batched = run(blk, u, v);
  blk.use_scalar_loop(true);
  const Run scalar = run(blk, u, v);

  const std::string what = std::string(form == grip::Formulation::Reduced ? "reduced" : "assumed") +
                           " material " + std::to_string(mat.index()) + " J " + std::to_string(J);
  double fmax = 0, dmax = 0;
  for (size_t k = 0; k < u.size(); ++k) {
    fmax = std::max(fmax, std::abs(scalar.f[k]));
    dmax = std::max(dmax, std::abs(batched.f[k] - scalar.f[k]));
  }
  ASSERT_GT(fmax, 0.0) << what;
  EXPECT_LE(dmax / fmax, 1e-13) << what;
  EXPECT_EQ(batched.r.inverted, scalar.r.inverted) << what;
  EXPECT_LE(rel(batched.r.inverted_J, scalar.r.inverted_J), 1e-13) << what;
  if (invert_one) {
    // the element pushed through (or, by the same nodes, a neighbour before it)
    EXPECT_GE(scalar.r.inverted, 0) << what;
    EXPECT_LE(scalar.r.inverted, 22) << what;
  } else {
    EXPECT_EQ(scalar.r.inverted, -1) << what;
  }
  EXPECT_LE(rel(batched.r.dt_min, scalar.r.dt_min), 1e-13) << what;
  EXPECT_EQ(batched.r.dt_element, scalar.r.dt_element) << what;
  EXPECT_LE(rel(batched.r.viscous_power, scalar.r.viscous_power), 1e-13) << what;
  EXPECT_GT(scalar.r.viscous_power, 0.0) << what;
  EXPECT_LE(rel(batched.r.strain_energy, scalar.r.strain_energy), 1e-12) << what;
  EXPECT_LE(rel(batched.r.hourglass_energy, scalar.r.hourglass_energy), 1e-12) << what;
  EXPECT_GT(scalar.r.hourglass_energy, 0.0) << what;
}

const grip::Material kMaterials[] = {grip::LinearElastic{5e6, 0.45}, grip::NeoHookean{0.5e6, 50e6},
                                     grip::MooneyRivlin{0.4e6, 0.1e6, 50e6}};

TEST(ElementBatches, ReducedMatchesTheScalarLoop) {
  EXPECT_GE(grip::ElementBlock::batch_width(), 2);
  for (const auto& m : kMaterials)
    for (double J : {1.01, 0.3, 3.0, 0.12, 6.0}) compare(grip::Formulation::Reduced, m, J, false);
}

TEST(ElementBatches, AssumedStrainMatchesTheScalarLoop) {
  for (const auto& m : kMaterials)
    for (double J : {1.01, 0.3, 3.0, 0.12, 6.0})
      compare(grip::Formulation::AssumedStrain, m, J, false);
}

TEST(ElementBatches, OnePointFbarMatchesTheScalarLoop) {
  for (const auto& m : kMaterials)
    for (double J : {1.01, 0.3, 3.0, 0.12, 6.0})
      compare(grip::Formulation::OnePointFbar, m, J, false);
}

TEST(ElementBatches, InvertedElementAsTheScalarLoop) {
  for (const auto form : {grip::Formulation::Reduced, grip::Formulation::AssumedStrain,
                          grip::Formulation::OnePointFbar})
    for (const auto& m : kMaterials) compare(form, m, 1.01, true);
}

}  // namespace
