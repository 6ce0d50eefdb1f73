#include "physics/membrane.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace grip {

namespace {

constexpr double kDeg = M_PI / 180.0;
// quad corners in (xi, eta), counter-clockwise
constexpr double kCorner[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};

void cross(const double* a, const double* b, double* c) {
  c[0] = a[1] * b[2] - a[2] * b[1];
  c[1] = a[2] * b[0] - a[0] * b[2];
  c[2] = a[0] * b[1] - a[1] * b[0];
}
double dot(const double* a, const double* b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

}  // namespace

MembraneBlock::MembraneBlock(std::vector<std::array<int, 4>> quads, const double* x0,
                             const std::vector<RebarLayer>& layers, const MembraneDirection& dir,
                             double mass_per_area)
    : quads_(std::move(quads)),
      num_layers_(static_cast<int>(layers.size())),
      mass_per_area_(mass_per_area) {
  for (const auto& l : layers) {
    k_.push_back(l.stiffness);
    cf_.push_back(l.compression_factor);
  }
  const int nq = num_quads(), nl = num_layers_;
  gp_.assign(size_t(nq) * 4 * nl * 5, 0.0);
  dir_.assign(size_t(nq) * 4 * nl * 3, 0.0);
  mass_weights_.assign(size_t(nq) * 4, 0.0);
  const double g = 1.0 / std::sqrt(3.0);
  for (int q = 0; q < nq; ++q) {
    const auto& c = quads_[q];
    for (int p = 0; p < 4; ++p) {
      const double xi = g * kCorner[p][0], eta = g * kCorner[p][1];
      double N[4], dNx[4], dNe[4];
      for (int a = 0; a < 4; ++a) {
        N[a] = 0.25 * (1 + kCorner[a][0] * xi) * (1 + kCorner[a][1] * eta);
        dNx[a] = 0.25 * kCorner[a][0] * (1 + kCorner[a][1] * eta);
        dNe[a] = 0.25 * kCorner[a][1] * (1 + kCorner[a][0] * xi);
      }
      double G1[3] = {}, G2[3] = {}, X[3] = {};
      for (int a = 0; a < 4; ++a)
        for (int d = 0; d < 3; ++d) {
          const double xa = x0[3 * c[a] + d];
          G1[d] += dNx[a] * xa;
          G2[d] += dNe[a] * xa;
          X[d] += N[a] * xa;
        }
      double n[3];
      cross(G1, G2, n);
      const double dA = std::sqrt(dot(n, n));  // Gauss weight 1
      if (!(dA > 0)) throw std::invalid_argument("quad " + std::to_string(q) + " has zero area");
      for (int d = 0; d < 3; ++d) n[d] /= dA;
      area_ += dA;
      for (int a = 0; a < 4; ++a) mass_weights_[4 * size_t(q) + a] += N[a] * dA;
      // reference direction at the point, projected onto the tangent plane
      double r[3];
      if (dir.circumferential) {
        double rel[3];
        for (int d = 0; d < 3; ++d) rel[d] = X[d] - dir.point[d];
        cross(dir.axis, rel, r);
      } else {
        for (int d = 0; d < 3; ++d) r[d] = dir.direction[d];
      }
      const double r0 = std::sqrt(dot(r, r)), rn = dot(r, n);
      for (int d = 0; d < 3; ++d) r[d] -= rn * n[d];
      const double rl = std::sqrt(dot(r, r));
      if (!(rl > 1e-6 * r0))
        throw std::invalid_argument("the reference direction is normal to quad " +
                                    std::to_string(q) + " (or the quad is on the axis)");
      for (int d = 0; d < 3; ++d) r[d] /= rl;
      double s[3];
      cross(n, r, s);  // the tangent plane's second axis: angle +90 deg
      // metric of (G1, G2): D_a = alpha dN/dxi + beta dN/deta with A = alpha G1 + beta G2
      const double g11 = dot(G1, G1), g12 = dot(G1, G2), g22 = dot(G2, G2);
      const double det = g11 * g22 - g12 * g12;
      for (int l = 0; l < nl; ++l) {
        const double th = layers[l].angle_deg * kDeg;
        double A[3];
        for (int d = 0; d < 3; ++d) A[d] = std::cos(th) * r[d] + std::sin(th) * s[d];
        const double b1 = dot(G1, A), b2 = dot(G2, A);
        const double alpha = (g22 * b1 - g12 * b2) / det, beta = (g11 * b2 - g12 * b1) / det;
        double* o = &gp_[((size_t(q) * 4 + p) * nl + l) * 5];
        o[0] = dA;
        for (int d = 0; d < 3; ++d) dir_[((size_t(q) * 4 + p) * nl + l) * 3 + d] = A[d];
        for (int a = 0; a < 4; ++a) o[1 + a] = alpha * dNx[a] + beta * dNe[a];
      }
    }
  }
}

void MembraneBlock::add_lumped_mass(double* mass) const {
  for (int q = 0; q < num_quads(); ++q)
    for (int a = 0; a < 4; ++a)
      mass[quads_[q][a]] += mass_per_area_ * mass_weights_[4 * size_t(q) + a];
}

void MembraneBlock::add_stiffness_row_sums(double* rows) const {
  // K_(ai)(bj) = sum_points,layers k w dA D_a D_b A_i A_j at the reference state (t = A)
  const int nl = num_layers_;
  for (int q = 0; q < num_quads(); ++q)
    for (int p = 0; p < 4; ++p)
      for (int l = 0; l < nl; ++l) {
        const double* o = &gp_[((size_t(q) * 4 + p) * nl + l) * 5];
        const double* A = &dir_[((size_t(q) * 4 + p) * nl + l) * 3];
        const double sD = std::abs(o[1]) + std::abs(o[2]) + std::abs(o[3]) + std::abs(o[4]);
        const double sA = std::abs(A[0]) + std::abs(A[1]) + std::abs(A[2]);
        for (int a = 0; a < 4; ++a)
          for (int i = 0; i < 3; ++i)
            rows[3 * quads_[q][a] + i] += k_[l] * o[0] * std::abs(o[1 + a] * A[i]) * sD * sA;
      }
}

MembraneStepResult MembraneBlock::add_forces(const double* x0, const double* u, double* f,
                                             bool energies) const {
  MembraneStepResult r;
  const int nl = num_layers_;
  for (int q = 0; q < num_quads(); ++q) {
    const auto& c = quads_[q];
    double x[4][3];
    for (int a = 0; a < 4; ++a)
      for (int d = 0; d < 3; ++d) x[a][d] = x0[3 * c[a] + d] + u[3 * c[a] + d];
    double fe[4][3] = {};
    for (int p = 0; p < 4; ++p)
      for (int l = 0; l < nl; ++l) {
        const double* o = &gp_[((size_t(q) * 4 + p) * nl + l) * 5];
        double t[3] = {};
        for (int a = 0; a < 4; ++a)
          for (int d = 0; d < 3; ++d) t[d] += o[1 + a] * x[a][d];
        const double E = 0.5 * (dot(t, t) - 1.0);
        const double k = E < 0 ? k_[l] * cf_[l] : k_[l];
        const double S = k * E * o[0];
        for (int a = 0; a < 4; ++a)
          for (int d = 0; d < 3; ++d) fe[a][d] += S * o[1 + a] * t[d];
        if (energies) r.strain_energy += 0.5 * k * E * E * o[0];
      }
    for (int a = 0; a < 4; ++a)
      for (int d = 0; d < 3; ++d) f[3 * c[a] + d] -= fe[a][d];
  }
  return r;
}

}  // namespace grip
