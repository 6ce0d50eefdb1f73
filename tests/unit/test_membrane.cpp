// The membrane with cord layers (physics/membrane.hpp) against closed forms:
//   - a square membrane stretched uniformly along x by lambda, cords along, across and at 45 deg
//     to the stretch: the force on the edge x = L is S (F A) (A . e_x) L with S = k (|F A|^2 -
//     1)/2 per reference width (exact for a uniform F on a bilinear quad: to 1e-12);
//   - compression: the compression factor scales it;
//   - a rigid rotation of 90 deg leaves the cord energy and turns the forces (1e-12);
//   - the force is the gradient of the stored energy (central differences, 1e-6 relative);
//   - the stable-step bound (Gershgorin on the assembled M^-1 K) is conservative and not far
//     from 2 / omega_max (power iteration on finite differences of the force): between 0.5 and
//     1 times on a distorted quad, 0.95 and 1 on a uniform strip (where it is exact).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "physics/membrane.hpp"

namespace {

using grip::MembraneBlock;
using grip::MembraneDirection;
using grip::RebarLayer;

constexpr double kL = 0.02, kK = 5e6;

std::vector<double> square() {  // unit square of side kL in the x-y plane, normal +z
  return {0, 0, 0, kL, 0, 0, kL, kL, 0, 0, kL, 0};
}

MembraneBlock block(const std::vector<double>& x0, double angle, double cf = 1.0) {
  RebarLayer l;
  l.stiffness = kK;
  l.angle_deg = angle;
  l.compression_factor = cf;
  return MembraneBlock({{0, 1, 2, 3}}, x0.data(), {l}, MembraneDirection{}, 2.0);
}

// displacement of the uniform stretch x -> lambda x
std::vector<double> stretch_x(const std::vector<double>& x0, double lambda) {
  std::vector<double> u(12, 0.0);
  for (int a = 0; a < 4; ++a) u[3 * a] = (lambda - 1) * x0[3 * a];
  return u;
}

// force the membrane exerts on the edge x = L (nodes 1 and 2): the internal force f_int
void edge_force(const MembraneBlock& b, const std::vector<double>& x0, const std::vector<double>& u,
                double F[3]) {
  std::vector<double> f(12, 0.0);
  b.add_forces(x0.data(), u.data(), f.data(), false);
  for (int d = 0; d < 3; ++d) F[d] = -(f[3 + d] + f[6 + d]);
}

TEST(Membrane, UniformStretchAlongAcrossAnd45DegToTheCords) {
  const auto x0 = square();
  const double lambda = 1.01;
  for (double angle : {0.0, 90.0, 45.0, -30.0}) {
    const MembraneBlock b = block(x0, angle);
    const double th = angle * M_PI / 180;
    const double A[3] = {std::cos(th), std::sin(th), 0};
    const double t[3] = {lambda * A[0], A[1], 0};
    const double E = 0.5 * (t[0] * t[0] + t[1] * t[1] - 1);
    const double S = kK * E;
    double F[3];
    edge_force(b, x0, stretch_x(x0, lambda), F);
    const double scale = kK * (lambda - 1) * kL;  // the force of cords along x, to first order
    for (int d = 0; d < 3; ++d)
      EXPECT_NEAR(F[d], S * t[d] * A[0] * kL, 1e-12 * scale) << "angle " << angle << ", " << d;
    std::vector<double> f(12, 0.0);
    const auto u = stretch_x(x0, lambda);
    const double W = b.add_forces(x0.data(), u.data(), f.data(), true).strain_energy;
    EXPECT_NEAR(W, 0.5 * kK * E * E * kL * kL, 1e-12 * 0.5 * kK * 1e-4 * kL * kL);
  }
  // across: nothing
  double F[3];
  edge_force(block(x0, 90.0), x0, stretch_x(x0, lambda), F);
  EXPECT_NEAR(F[0], 0.0, 1e-12 * kK * kL);
}

TEST(Membrane, CompressionFactorScalesTheCompressiveForce) {
  const auto x0 = square();
  double Ft[3], Fc[3];
  edge_force(block(x0, 0.0, 1.0), x0, stretch_x(x0, 0.99), Ft);
  edge_force(block(x0, 0.0, 0.1), x0, stretch_x(x0, 0.99), Fc);
  EXPECT_LT(Ft[0], 0.0);  // the edge is pulled back out: compressive cord force pushes
  EXPECT_NEAR(Fc[0], 0.1 * Ft[0], 1e-12 * std::abs(Ft[0]));
  // tension unaffected by the factor
  edge_force(block(x0, 0.0, 1.0), x0, stretch_x(x0, 1.01), Ft);
  edge_force(block(x0, 0.0, 0.1), x0, stretch_x(x0, 1.01), Fc);
  EXPECT_NEAR(Fc[0], Ft[0], 1e-12 * std::abs(Ft[0]));
}

// a distorted, warped quad with two layers at +-20 deg, stretched non-uniformly
struct Distorted {
  std::vector<double> x0 = {0, 0, 0, 0.021, 0.001, 0.0005, 0.019, 0.022, 0.001, -0.002, 0.018, 0};
  std::vector<double> u = {0.0001, -0.00005, 0, 0.0003,  0.0001, 0.0002,
                           0.0004, 0.0002,   0, -0.0001, 0.0003, -0.0001};
  MembraneBlock b() const {
    RebarLayer a{5e7, 20.0, 0.5}, c{5e7, -20.0, 0.5};
    return MembraneBlock({{0, 1, 2, 3}}, x0.data(), {a, c}, MembraneDirection{}, 2.0);
  }
};

TEST(Membrane, ForceIsTheGradientOfTheStoredEnergy) {
  Distorted d;
  const MembraneBlock b = d.b();
  std::vector<double> f(12, 0.0);
  b.add_forces(d.x0.data(), d.u.data(), f.data(), false);
  double fmax = 0;
  for (double v : f) fmax = std::max(fmax, std::abs(v));
  const double h = 1e-9;
  for (int i = 0; i < 12; ++i) {
    auto up = d.u, um = d.u;
    up[i] += h;
    um[i] -= h;
    std::vector<double> g(12, 0.0);
    const double Wp = b.add_forces(d.x0.data(), up.data(), g.data(), true).strain_energy;
    const double Wm = b.add_forces(d.x0.data(), um.data(), g.data(), true).strain_energy;
    EXPECT_NEAR(-f[i], (Wp - Wm) / (2 * h), 1e-6 * fmax) << "component " << i;
  }
}

TEST(Membrane, RigidRotationKeepsTheEnergyAndTurnsTheForces) {
  Distorted d;
  const MembraneBlock b = d.b();
  // rotation by 90 deg about the unit axis n (Rodrigues: R = I + sin K + (1 - cos) K^2 = I + K +
  // K^2)
  const double n[3] = {1 / std::sqrt(3.0), 1 / std::sqrt(3.0), 1 / std::sqrt(3.0)};
  const double K[9] = {0, -n[2], n[1], n[2], 0, -n[0], -n[1], n[0], 0};
  double R[9];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      double k2 = 0;
      for (int m = 0; m < 3; ++m) k2 += K[3 * i + m] * K[3 * m + j];
      R[3 * i + j] = (i == j ? 1.0 : 0.0) + K[3 * i + j] + k2;
    }
  std::vector<double> ur(12);
  for (int a = 0; a < 4; ++a)
    for (int i = 0; i < 3; ++i) {
      double x = 0;
      for (int j = 0; j < 3; ++j) x += R[3 * i + j] * (d.x0[3 * a + j] + d.u[3 * a + j]);
      ur[3 * a + i] = x - d.x0[3 * a + i];
    }
  std::vector<double> f(12, 0.0), fr(12, 0.0);
  const double W = b.add_forces(d.x0.data(), d.u.data(), f.data(), true).strain_energy;
  const double Wr = b.add_forces(d.x0.data(), ur.data(), fr.data(), true).strain_energy;
  EXPECT_GT(W, 0.0);
  EXPECT_NEAR(Wr, W, 1e-12 * W);
  double fmax = 0;
  for (double v : f) fmax = std::max(fmax, std::abs(v));
  for (int a = 0; a < 4; ++a)
    for (int i = 0; i < 3; ++i) {
      double Rf = 0;
      for (int j = 0; j < 3; ++j) Rf += R[3 * i + j] * f[3 * a + j];
      EXPECT_NEAR(fr[3 * a + i], Rf, 1e-10 * fmax);
    }
  // and an unstretched rotated membrane has no force
  std::vector<double> u0(12);
  for (int a = 0; a < 4; ++a)
    for (int i = 0; i < 3; ++i) {
      double x = 0;
      for (int j = 0; j < 3; ++j) x += R[3 * i + j] * d.x0[3 * a + j];
      u0[3 * a + i] = x - d.x0[3 * a + i];
    }
  std::vector<double> f0(12, 0.0);
  b.add_forces(d.x0.data(), u0.data(), f0.data(), false);
  for (double v : f0) EXPECT_NEAR(v, 0.0, 1e-12 * fmax);
}

// the Gershgorin bound of the assembled cords against 2 / omega_max of M^-1 K
void check_stable_step(const MembraneBlock& b, const std::vector<double>& x0,
                       const std::vector<double>& m, double lo) {
  const size_t n = m.size();
  std::vector<double> rows(3 * n, 0.0);
  b.add_stiffness_row_sums(rows.data());
  double w2 = 0;
  for (size_t i = 0; i < n; ++i)
    for (int d = 0; d < 3; ++d) w2 = std::max(w2, rows[3 * i + d] / m[i]);
  const double dt = 2 / std::sqrt(w2);
  // omega_max^2 at the reference state by power iteration on finite differences of the force
  auto Kx = [&](const std::vector<double>& x) {
    const double eps = 1e-9;
    std::vector<double> up(3 * n), um(3 * n), fp(3 * n, 0.0), fm(3 * n, 0.0), y(3 * n);
    for (size_t i = 0; i < 3 * n; ++i) up[i] = eps * x[i], um[i] = -eps * x[i];
    b.add_forces(x0.data(), up.data(), fp.data(), false);
    b.add_forces(x0.data(), um.data(), fm.data(), false);
    for (size_t i = 0; i < 3 * n; ++i) y[i] = -(fp[i] - fm[i]) / (2 * eps);
    return y;
  };
  std::vector<double> x(3 * n);
  for (size_t i = 0; i < 3 * n; ++i) x[i] = std::sin(1.0 + 7.3 * i);
  double lam = 0;
  for (int it = 0; it < 5000; ++it) {
    const auto y = Kx(x);
    double num = 0, den = 0;
    for (size_t i = 0; i < 3 * n; ++i) num += x[i] * y[i], den += m[i / 3] * x[i] * x[i];
    lam = num / den;
    double nrm = 0;
    for (size_t i = 0; i < 3 * n; ++i) x[i] = y[i] / m[i / 3], nrm += x[i] * x[i];
    for (double& v : x) v /= std::sqrt(nrm);
  }
  const double dt_exact = 2 / std::sqrt(lam);
  std::printf("  membrane stable step: bound %.4g s, exact %.4g s (ratio %.3f)\n", dt, dt_exact,
              dt / dt_exact);
  EXPECT_LE(dt, dt_exact * (1 + 1e-6));
  EXPECT_GE(dt, lo * dt_exact);
}

TEST(Membrane, StableStepBoundIsConservativeAndClose) {
  // one distorted quad, two layers, unequal masses (its own plus some rubber)
  Distorted d;
  std::vector<double> m(4, 0.0);
  d.b().add_lumped_mass(m.data());
  m[0] += 1e-4, m[2] += 3e-4;
  check_stable_step(d.b(), d.x0, m, 0.5);
  // a strip of 8 square quads with cords along it and equal masses: the shortest wave of a
  // uniform chain, where the bound is exact (a node's stiffness comes from two quads)
  const int nq = 8;
  std::vector<double> x0;
  std::vector<std::array<int, 4>> quads;
  for (int i = 0; i <= nq; ++i)
    for (double y : {0.0, kL}) x0.insert(x0.end(), {i * kL, y, 0.0});
  for (int i = 0; i < nq; ++i) quads.push_back({2 * i, 2 * i + 2, 2 * i + 3, 2 * i + 1});
  RebarLayer l{kK, 0.0, 1.0};
  MembraneBlock strip(quads, x0.data(), {l}, MembraneDirection{}, 1.0);
  std::vector<double> ms(2 * (nq + 1), 1e-4);
  check_stable_step(strip, x0, ms, 0.95);
}

TEST(Membrane, DirectionNormalToTheSurfaceIsAnError) {
  const auto x0 = square();
  RebarLayer l{kK, 0.0, 1.0};
  MembraneDirection dir;
  dir.direction[0] = 0, dir.direction[2] = 1;
  EXPECT_THROW(MembraneBlock({{0, 1, 2, 3}}, x0.data(), {l}, dir, 1.0), std::invalid_argument);
}

TEST(Membrane, CircumferentialDirectionOfARing) {
  // a quad of a cylinder of radius 0.3 about y: the circumferential direction is y x r
  const double R = 0.3, a = 0.05;
  std::vector<double> x0 = {R * std::sin(-a),
                            -0.01,
                            R * std::cos(-a),
                            R * std::sin(a),
                            -0.01,
                            R * std::cos(a),
                            0.01,
                            0,
                            0,
                            0,
                            0,
                            0};
  x0[6] = R * std::sin(a), x0[7] = 0.01, x0[8] = R * std::cos(a);
  x0[9] = R * std::sin(-a), x0[10] = 0.01, x0[11] = R * std::cos(-a);
  MembraneDirection dir;
  dir.circumferential = true;
  dir.axis[0] = 0, dir.axis[1] = 1, dir.axis[2] = 0;
  RebarLayer l{kK, 0.0, 1.0};
  MembraneBlock b({{0, 1, 2, 3}}, x0.data(), {l}, dir, 1.0);
  // a hoop stretch (radius x 1.01) loads the cords; an axial one does not
  std::vector<double> uh(12), uz(12, 0.0), f(12, 0.0);
  for (int i = 0; i < 4; ++i) {
    uh[3 * i] = 0.01 * x0[3 * i], uh[3 * i + 1] = 0, uh[3 * i + 2] = 0.01 * x0[3 * i + 2];
    uz[3 * i + 1] = 0.01 * x0[3 * i + 1];
  }
  const double Wh = b.add_forces(x0.data(), uh.data(), f.data(), true).strain_energy;
  const double Wz = b.add_forces(x0.data(), uz.data(), f.data(), true).strain_energy;
  EXPECT_GT(Wh, 0.0);
  EXPECT_NEAR(Wz, 0.0, 1e-12 * Wh);
  // the chord of the facet is shorter than the arc: the hoop strain of the facet is exact
  const double E = 0.5 * (1.01 * 1.01 - 1);
  EXPECT_NEAR(Wh, 0.5 * kK * E * E * b.area(), 1e-9 * Wh);
}

}  // namespace
