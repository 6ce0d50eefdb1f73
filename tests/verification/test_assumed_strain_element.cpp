// The `assumed_strain` hex8 (1 point + co-rotational assumed-strain stabilisation, docs/theory.md
// section 3) on single elements and small meshes, against exact values:
//
// 1. Pure bending of one rectangular element (any aspect ratio, any orientation): the nodal
//    values of the exact pure-bending field of a beam (uniaxial stress sigma_xx = E kappa y)
//      u_x = kappa x y,  u_y = -kappa/2 (x^2 + nu (y^2 - z^2)),  u_z = -nu kappa y z
//    must give the exact strain energy E kappa^2 I L / 2, at nu = 0.3 and at K/G = 1000 (no
//    volumetric locking), with linear_elastic and (at kappa small) neo-Hookean. The stabilisation
//    carries all of it (the centre strain of that field is zero), so this checks the assumed
//    strain and its Poisson term exactly; 1e-10 is rounding (a few hundred products). The other
//    formulations are recorded for comparison (full: shear locking; reduced: the user
//    coefficient).
// 2. Rigid rotation by 90 degrees of a distorted 2 x 2 x 2 mesh: no force, no energy (1e-10 of
//    the force and energy of a 1 % stretch: rounding of the rotation).
// 3. Objectivity: a distorted element with a homogeneous stretch and all 12 hourglass patterns,
//    rotated as a whole by two large rotations: the same hourglass and strain energies (1e-10
//    relative) and forces rotated with it (1e-10 of the largest force). The stabilisation is
//    anisotropic (it depends on the element axes), so without the co-rotation R it fails this
//    check (measured with R = I: energy changes of order 1e-1). `reduced` is recorded for
//    comparison: its isotropic FB stiffness kappa |q|^2 is objective as it is, since
//    q = sum_a gamma_a x_a rotates with the body.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <variant>
#include <vector>

#include "mesh/mesh.hpp"
#include "physics/element_block.hpp"
#include "physics/tensor3.hpp"
#include "tests/support/record.hpp"

namespace {

using grip::Formulation;

const char* name(Formulation f) {
  switch (f) {
    case Formulation::Reduced:
      return "reduced";
    case Formulation::Full:
      return "full";
    case Formulation::Fbar:
      return "fbar";
    case Formulation::OnePointFbar:
      return "one_point_fbar";
    default:
      return "assumed_strain";
  }
}

// Rotation by angle t about the unit vector n (Rodrigues), row-major.
std::array<double, 9> rotation(double t, double nx, double ny, double nz) {
  const double s = std::sqrt(nx * nx + ny * ny + nz * nz);
  nx /= s, ny /= s, nz /= s;
  const double c = std::cos(t), si = std::sin(t), C = 1 - c;
  return {c + nx * nx * C,       nx * ny * C - nz * si, nx * nz * C + ny * si,
          ny * nx * C + nz * si, c + ny * ny * C,       ny * nz * C - nx * si,
          nz * nx * C - ny * si, nz * ny * C + nx * si, c + nz * nz * C};
}

void apply(const std::array<double, 9>& Q, const double* x, double* y) {
  for (int i = 0; i < 3; ++i) y[i] = Q[3 * i] * x[0] + Q[3 * i + 1] * x[1] + Q[3 * i + 2] * x[2];
}

grip::ElementParams params(Formulation f) {
  grip::ElementParams p;
  p.formulation = f;
  p.density = 1000.0;
  return p;
}

double energy_of(const grip::ElementBlock& b, const std::vector<double>& u, double* hg = nullptr,
                 std::vector<double>* force = nullptr) {
  std::vector<double> v(u.size(), 0.0), f(u.size(), 0.0);
  const grip::ElementStepResult r = b.internal_forces(u.data(), v.data(), f.data(), true);
  EXPECT_EQ(r.inverted, -1);
  if (hg) *hg = r.hourglass_energy;
  if (force) *force = f;
  return r.strain_energy + r.hourglass_energy;
}

// ---- 1. pure bending -----------------------------------------------------------------------

// One element [-a, a] x [-b, b] x [-c, c] mapped by the rotation Q0; the bending field in the
// element's own axes, rotated with it. Returns element energy / exact energy.
double bending_ratio(Formulation form, const grip::Material& mat, double E, double nu, double a,
                     double b, double c, const std::array<double, 9>& Q0, double kappa) {
  const double xi[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                           {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
  std::vector<double> x0(24), u(24);
  for (int n = 0; n < 8; ++n) {
    const double p[3] = {a * xi[n][0], b * xi[n][1], c * xi[n][2]};
    const double w[3] = {kappa * p[0] * p[1],
                         -0.5 * kappa * (p[0] * p[0] + nu * (p[1] * p[1] - p[2] * p[2])),
                         -nu * kappa * p[1] * p[2]};
    apply(Q0, p, &x0[3 * n]);
    apply(Q0, w, &u[3 * n]);
  }
  const grip::ElementBlock blk({{0, 1, 2, 3, 4, 5, 6, 7}}, x0.data(), mat, params(form));
  // exact: int E kappa^2 y^2 / 2 dV = E kappa^2 (2a)(2c)(2b)^3 / 24
  const double exact = E * kappa * kappa * (2 * a) * (2 * c) * std::pow(2 * b, 3) / 24.0;
  double hg = 0;
  const double total = energy_of(blk, u, &hg);
  // neo-Hookean at F = I to rounding: its W(F) is rounding noise (C10 1e-16 against an energy
  // density G 1e-18), so the 1-point formulations are compared by their hourglass energy
  const bool one_point = form == Formulation::Reduced || form == Formulation::AssumedStrain ||
                         form == Formulation::OnePointFbar;
  return (std::holds_alternative<grip::NeoHookean>(mat) && one_point ? hg : total) / exact;
}

TEST(AssumedStrain, PureBendingEnergyIsExact) {
  const auto Q0 = rotation(0.7, 1.0, -2.0, 0.5);
  const auto I = rotation(0.0, 0, 0, 1);
  struct Case {
    const char* what;
    double nu;
    bool neo;
  };
  const Case cases[] = {
      {"linear_elastic nu = 0.3", 0.3, false},
      {"linear_elastic K/G = 1000", (3 * 1000.0 - 2) / (2 * (3 * 1000.0 + 1)), false},
      {"neo_hookean K/G = 1000", (3 * 1000.0 - 2) / (2 * (3 * 1000.0 + 1)), true}};
  const double G = 1e6;
  for (const Case& cs : cases) {
    const double E = 2 * G * (1 + cs.nu), K = E / (3 * (1 - 2 * cs.nu));
    const grip::Material mat = cs.neo ? grip::Material(grip::NeoHookean{G / 2, K})
                                      : grip::Material(grip::LinearElastic{E, cs.nu});
    // kappa: strain kappa b = 1e-9 (neo-Hookean: linear regime to 1e-9)
    for (double aspect : {1.0, 5.0}) {
      const double a = 0.005 * aspect, b = 0.005, c = 0.004;
      const double kappa = 1e-9 / b;
      for (const auto* Q : {&I, &Q0}) {
        const double r =
            bending_ratio(Formulation::AssumedStrain, mat, E, cs.nu, a, b, c, *Q, kappa);
        EXPECT_NEAR(r, 1.0, 1e-10) << cs.what << ", aspect " << aspect;
        if (Q == &Q0)
          grip::test::record(std::string("pure bending of one element, ") + cs.what,
                             "assumed_strain energy / exact - 1", r - 1, 1e-10)
              .level("element aspect ratio", aspect)
              .note("nodal values of the exact field, element rotated");
      }
      for (Formulation f : {Formulation::Reduced, Formulation::Full, Formulation::Fbar,
                            Formulation::OnePointFbar}) {
        const double r = bending_ratio(f, mat, E, cs.nu, a, b, c, Q0, kappa);
        grip::test::record(std::string("pure bending of one element, ") + cs.what,
                           std::string(name(f)) + " energy / exact", r, NAN)
            .info()
            .value("element aspect ratio", aspect);
      }
    }
  }
  // the check can fail: full integration locks in shear (ratio > 1.5 at aspect 5)
  const double rf = bending_ratio(Formulation::Full, grip::LinearElastic{2.6e6, 0.3}, 2.6e6, 0.3,
                                  0.025, 0.005, 0.004, I, 1e-7);
  EXPECT_GT(rf, 1.5);
}

// ---- 1b. the force is the gradient of the energy ---------------------------------------------

// The stabilisation's energy G_t(F) Ehat(q) is a potential of the nodal positions; the internal
// force must be -dE/du, including the variation of the co-rotation R and of the current shear
// modulus G_t(F) (without the R term the assumed-strain block of test_energy_free_vibration.cpp
// had a 1.0 % energy error, with R but the moduli not differentiated 0.50 %). Checked for the
// three materials. The stabilisation's part is isolated by subtracting the same element with
// `reduced` at hourglass_stiffness 0 (the same 1-point stress). Central differences, step 1e-7 of
// the element size: truncation and rounding ~1e-8 of the force; bound 1e-6.
TEST(AssumedStrain, HourglassForceIsTheEnergyGradient) {
  const double X[8][3] = {{0, 0, 0},
                          {0.011, 0.0005, -0.001},
                          {0.012, 0.009, 0.0008},
                          {-0.0005, 0.010, 0},
                          {0.001, -0.0008, 0.009},
                          {0.010, 0.0, 0.011},
                          {0.0115, 0.0105, 0.0095},
                          {0.0002, 0.0095, 0.010}};
  const double h[4][8] = {{1, -1, 1, -1, 1, -1, 1, -1},
                          {1, 1, -1, -1, -1, -1, 1, 1},
                          {1, -1, -1, 1, -1, 1, 1, -1},
                          {-1, 1, -1, 1, 1, -1, 1, -1}};
  const auto Q = rotation(0.6, 1, -1, 2);
  const double H[9] = {0.05, 0.02, -0.01, 0.0, -0.04, 0.015, 0.01, 0.0, 0.08};
  std::vector<double> x0(&X[0][0], &X[0][0] + 24), u(24);
  for (int a = 0; a < 8; ++a) {
    double x[3];
    for (int i = 0; i < 3; ++i) {
      x[i] = X[a][i];
      for (int j = 0; j < 3; ++j) x[i] += H[3 * i + j] * X[a][j];
      for (int m = 0; m < 4; ++m) x[i] += 3e-4 * (1 + 0.3 * m + 0.7 * i) * h[m][a];
    }
    double y[3];
    apply(Q, x, y);
    for (int i = 0; i < 3; ++i) u[3 * a + i] = y[i] - X[a][i];
  }
  for (Formulation form : {Formulation::AssumedStrain, Formulation::OnePointFbar})
    for (const grip::Material& mat : {grip::Material(grip::LinearElastic{3e6, 0.45}),
                                      grip::Material(grip::NeoHookean{0.5e6, 50e6}),
                                      grip::Material(grip::MooneyRivlin{0.4e6, 0.1e6, 500e6})}) {
      const grip::ElementBlock as({{0, 1, 2, 3, 4, 5, 6, 7}}, x0.data(), mat, params(form));
      grip::ElementParams p0 = params(Formulation::Reduced);
      p0.hourglass_stiffness = 0.0;
      const grip::ElementBlock one({{0, 1, 2, 3, 4, 5, 6, 7}}, x0.data(), mat, p0);
      std::vector<double> fa, f1;
      double hg = 0, dummy = 0;
      energy_of(as, u, &hg, &fa);
      energy_of(one, u, &dummy, &f1);
      double fmax = 0;
      for (int k = 0; k < 24; ++k) fmax = std::max(fmax, std::abs(fa[k] - f1[k]));
      ASSERT_GT(fmax, 0.0);
      const double step = 1e-9;  // 1e-7 of 10 mm
      double worst = 0;
      for (int k = 0; k < 24; ++k) {
        std::vector<double> up = u, um = u;
        up[k] += step;
        um[k] -= step;
        double hp = 0, hm = 0;
        energy_of(as, up, &hp);
        energy_of(as, um, &hm);
        const double dE = (hp - hm) / (2 * step);
        // the block adds -dE/du into f
        worst = std::max(worst, std::abs(-(fa[k] - f1[k]) - dE) / fmax);
      }
      std::printf("  hourglass energy %.4g J, max hourglass force %.4g N, FD mismatch %.3g\n", hg,
                  fmax, worst);
      EXPECT_LT(worst, 1e-6);
      grip::test::record(
          std::string("hourglass force vs -dE_hg/du, rotated distorted element, ") + name(form),
          "max |f + dE/du| / max |f|", worst, 1e-6)
          .note("central differences; includes the variation of R and G_t");
    }
}

// ---- 2. rigid rotation ---------------------------------------------------------------------

grip::Mesh distorted_mesh() {
  grip::Mesh m = grip::make_box({0.02, 0.01, 0.01}, {2, 2, 2});
  // move the interior and some boundary nodes off the grid (deterministic, ~20 % of a cell)
  for (int a = 0; a < m.num_nodes(); ++a)
    for (int i = 0; i < 3; ++i)
      m.x0[3 * a + i] += 0.001 * std::sin(1.3 * a + 2.1 * i + 0.4) * (i == 0 ? 2 : 1);
  grip::check_mesh(m, "distorted");
  return m;
}

TEST(AssumedStrain, RigidRotationBy90DegreesIsStressFree) {
  const grip::Mesh m = distorted_mesh();
  const int n = m.num_nodes();
  for (Formulation form : {Formulation::AssumedStrain, Formulation::OnePointFbar})
    for (const grip::Material& mat : {grip::Material(grip::NeoHookean{0.5e6, 500e6}),
                                      grip::Material(grip::MooneyRivlin{0.4e6, 0.1e6, 50e6})}) {
      const grip::ElementBlock blk(m.hex, m.x0.data(), mat, params(form));
      // scale: forces and energy of a 1 % stretch along x
      std::vector<double> u(3 * n, 0.0), f;
      for (int a = 0; a < n; ++a) u[3 * a] = 0.01 * m.x0[3 * a];
      const double e_ref = energy_of(blk, u, nullptr, &f);
      double f_ref = 0;
      for (double x : f) f_ref = std::max(f_ref, std::abs(x));
      for (const auto& Q : {rotation(M_PI / 2, 0, 0, 1), rotation(M_PI / 2, 1, 1, 1),
                            rotation(M_PI / 2, 1, 0, 0)}) {
        for (int a = 0; a < n; ++a) {
          double y[3];
          apply(Q, &m.x0[3 * a], y);
          for (int i = 0; i < 3; ++i) u[3 * a + i] = y[i] - m.x0[3 * a + i];
        }
        double hg = 0;
        const double e = energy_of(blk, u, &hg, &f);
        double fmax = 0;
        for (double x : f) fmax = std::max(fmax, std::abs(x));
        EXPECT_LT(fmax, 1e-10 * f_ref);
        EXPECT_LT(std::abs(e), 1e-10 * e_ref);
        EXPECT_LT(std::abs(hg), 1e-10 * e_ref);
        grip::test::record(std::string("rigid rotation by 90 deg, distorted 2x2x2, ") + name(form),
                           "max |f| / max |f| of a 1 % stretch", fmax / f_ref, 1e-10)
            .note("rounding of the rotation");
      }
    }
}

// ---- 3. objectivity of the stabilisation ---------------------------------------------------

TEST(AssumedStrain, StabilisationIsObjectiveUnderLargeRotation) {
  const double X[8][3] = {{0, 0, 0},
                          {0.011, 0.0005, -0.001},
                          {0.012, 0.009, 0.0008},
                          {-0.0005, 0.010, 0},
                          {0.001, -0.0008, 0.009},
                          {0.010, 0.0, 0.011},
                          {0.0115, 0.0105, 0.0095},
                          {0.0002, 0.0095, 0.010}};
  const double h[4][8] = {{1, -1, 1, -1, 1, -1, 1, -1},
                          {1, 1, -1, -1, -1, -1, 1, 1},
                          {1, -1, -1, 1, -1, 1, 1, -1},
                          {-1, 1, -1, 1, 1, -1, 1, -1}};
  const double H[9] = {0.05, 0.02, -0.01, 0.0, -0.04, 0.015, 0.01, 0.0, 0.08};
  std::vector<double> x0(&X[0][0], &X[0][0] + 24), u0(24);
  for (int a = 0; a < 8; ++a)
    for (int i = 0; i < 3; ++i) {
      double s = 0;
      for (int j = 0; j < 3; ++j) s += H[3 * i + j] * X[a][j];
      for (int m = 0; m < 4; ++m) s += 2e-4 * (1 + 0.3 * m + 0.7 * i) * h[m][a];
      u0[3 * a + i] = s;
    }
  for (Formulation form :
       {Formulation::AssumedStrain, Formulation::OnePointFbar, Formulation::Reduced}) {
    for (const grip::Material& mat : {grip::Material(grip::NeoHookean{0.5e6, 50e6}),
                                      grip::Material(grip::MooneyRivlin{0.4e6, 0.1e6, 500e6})}) {
      const grip::ElementBlock blk({{0, 1, 2, 3, 4, 5, 6, 7}}, x0.data(), mat, params(form));
      double hg0 = 0;
      std::vector<double> f0, f1;
      const double e0 = energy_of(blk, u0, &hg0, &f0);
      ASSERT_GT(hg0, 1e-3 * e0);  // the hourglass patterns carry energy
      double fscale = 0;
      for (double x : f0) fscale = std::max(fscale, std::abs(x));
      double worst_e = 0, worst_f = 0;
      for (const auto& Q : {rotation(M_PI / 2, 1, 2, 3), rotation(2.6, -1, 0.5, 0.2)}) {
        std::vector<double> u1(24);
        for (int a = 0; a < 8; ++a) {
          double x[3], y[3];
          for (int i = 0; i < 3; ++i) x[i] = X[a][i] + u0[3 * a + i];
          apply(Q, x, y);
          for (int i = 0; i < 3; ++i) u1[3 * a + i] = y[i] - X[a][i];
        }
        double hg1 = 0;
        const double e1 = energy_of(blk, u1, &hg1, &f1);
        worst_e = std::max({worst_e, std::abs(hg1 / hg0 - 1), std::abs(e1 / e0 - 1)});
        for (int a = 0; a < 8; ++a) {
          double Qf[3];
          apply(Q, &f0[3 * a], Qf);
          for (int i = 0; i < 3; ++i)
            worst_f = std::max(worst_f, std::abs(f1[3 * a + i] - Qf[i]) / fscale);
        }
      }
      const std::string cs =
          std::string("objectivity, distorted element rotated 90 and 149 deg, ") + name(form);
      std::printf("  %s: hourglass share %.3g, energy change %.3g, force change %.3g\n", cs.c_str(),
                  hg0 / e0, worst_e, worst_f);
      if (form != Formulation::Reduced) {
        EXPECT_LT(worst_e, 1e-10);
        EXPECT_LT(worst_f, 1e-10);
        grip::test::record(cs, "energy after rotation / before - 1", worst_e, 1e-10);
        grip::test::record(cs, "|f(Q x) - Q f(x)| / max |f|", worst_f, 1e-10);
      } else {
        grip::test::record(cs, "|f(Q x) - Q f(x)| / max |f|", worst_f, NAN)
            .info()
            .note("isotropic FB stiffness: q = sum gamma_a x_a rotates with the body");
      }
    }
  }
}

// ---- 4. one_point_fbar is B-bar on parallelepipeds ---------------------------------------------

// The stabilisation of `one_point_fbar` is the hourglass energy of the mean-dilatation element
// (docs/theory.md section 3), so on a parallelepiped its linear response is that of B-bar, which
// is grip's `fbar` linearised (mean dilatation, 2x2x2 for the deviatoric part). One element,
// box of 12 x 7 x 9 mm rotated in space, linear_elastic at nu = 0.3 and 0.4995, nodal
// displacements that are the 12 hourglass patterns (the box's h_m times a different amplitude per
// mode and component, rotated with the box) of 1e-8 strain: the centre strain is zero, so the
// whole energy is the hourglass energy in both. Energy / fbar's energy - 1 and the forces' largest
// difference / largest force. fbar's kinematics are nonlinear: its mean dilatation is quadratic
// in the hourglass amplitude, so its pressure is (K/G) x strain of the shear stresses: 1e-5 of
// the force at nu = 0.4995 (K/G = 1000), 1e-8 at nu = 0.3 (measured 9.0e-6 and 3.6e-8, and 100
// times more at 100 times the strain: the difference is fbar's nonlinearity, not the element's);
// bounds 1e-6 on the energy, 1e-4 on the forces. The check can fail: `assumed_strain` differs
// from B-bar by 17 % and 59 % of the energy here (asserted above 5 %, recorded).
TEST(OnePointFbar, IsBbarOnParallelepipeds) {
  const auto Q0 = rotation(0.9, 0.3, -1.0, 0.6);
  const double xi[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                           {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
  const double half[3] = {0.006, 0.0035, 0.0045};
  std::vector<double> x0(24), u(24);
  for (int n = 0; n < 8; ++n) {
    double p[3], w[3] = {0, 0, 0};
    for (int i = 0; i < 3; ++i) p[i] = half[i] * xi[n][i];
    const double h[4] = {xi[n][0] * xi[n][1], xi[n][1] * xi[n][2], xi[n][2] * xi[n][0],
                         xi[n][0] * xi[n][1] * xi[n][2]};
    for (int i = 0; i < 3; ++i)
      for (int m = 0; m < 4; ++m) w[i] += 5e-11 * (1 + 0.37 * m - 0.21 * i + 0.05 * m * i) * h[m];
    apply(Q0, p, &x0[3 * n]);
    apply(Q0, w, &u[3 * n]);
  }
  for (double nu : {0.3, 0.4995}) {
    const grip::Material mat(grip::LinearElastic{2.6e6, nu});
    auto run = [&](Formulation f, std::vector<double>& force) {
      const grip::ElementBlock b({{0, 1, 2, 3, 4, 5, 6, 7}}, x0.data(), mat, params(f));
      return energy_of(b, u, nullptr, &force);
    };
    std::vector<double> fo, fb, fa;
    const double eo = run(Formulation::OnePointFbar, fo), eb = run(Formulation::Fbar, fb);
    const double ea = run(Formulation::AssumedStrain, fa);
    double fmax = 0, dmax = 0;
    for (int k = 0; k < 24; ++k) {
      fmax = std::max(fmax, std::abs(fb[k]));
      dmax = std::max(dmax, std::abs(fo[k] - fb[k]));
    }
    const std::string cs = std::string("one element, rotated box, hourglass patterns, ") +
                           (nu < 0.4 ? "nu = 0.3" : "nu = 0.4995");
    std::printf("  %s: one_point_fbar / fbar energy - 1 = %.3g, force %.3g; assumed_strain %.3g\n",
                cs.c_str(), eo / eb - 1, dmax / fmax, ea / eb - 1);
    EXPECT_NEAR(eo / eb, 1.0, 1e-6) << cs;
    EXPECT_LT(dmax, 1e-4 * fmax) << cs;
    EXPECT_GT(std::abs(ea / eb - 1), 0.05) << cs;  // the check is not trivially met
    grip::test::record(cs + ", one_point_fbar against fbar", "energy / fbar's - 1", eo / eb - 1,
                       1e-6)
        .note("strains 1e-8");
    grip::test::record(cs + ", one_point_fbar against fbar", "max |f - f_fbar| / max |f_fbar|",
                       dmax / fmax, 1e-4)
        .note("fbar's pressure: (K/G) x strain");
    grip::test::record(cs + ", assumed_strain against fbar", "energy / fbar's - 1", ea / eb - 1,
                       NAN)
        .info();
  }
}

}  // namespace
