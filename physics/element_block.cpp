// Hex8 kernels. References: Flanagan & Belytschko, IJNME 17 (1981) 679 (uniform-strain
// B and hourglass vectors); de Souza Neto, Peric, Owen, IJSS 33 (1996) 3277 (F-bar);
// Belytschko & Bindeman, CMAME 105 (1993) 225 (assumed-strain stabilisation, ASQBI);
// Puso, IJNME 49 (2000) 1029 (physically stabilised one-point hexahedron);
// Abaqus Analysis User's Guide 6.3.3 (stable step with bulk viscosity).
#include "physics/element_block.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <type_traits>

#include "physics/tensor3.hpp"

namespace grip {

namespace {

// Natural coordinates of the 8 nodes (grip/Abaqus/Gmsh order).
constexpr double kXi[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                              {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
// Flanagan-Belytschko hourglass base vectors: xi*eta, eta*zeta, zeta*xi, xi*eta*zeta.
constexpr double kH[4][8] = {{1, -1, 1, -1, 1, -1, 1, -1},
                             {1, 1, -1, -1, -1, -1, 1, 1},
                             {1, -1, -1, 1, -1, 1, 1, -1},
                             {-1, 1, -1, 1, 1, -1, 1, -1}};

// The Flanagan-Belytschko hourglass shape vectors gamma_ma = (h_ma - hx_m . B_a) / 8, with
// hx_m = sum_b h_mb X_b, are never formed: since sum_a B_a u_a^T = (F - I)^T,
//   q_m = sum_a gamma_ma u_a = (sum_a h_ma u_a - (F - I) hx_m) / 8,
// and the nodal forces of mode forces H_m,
//   sum_m gamma_ma H_m = sum_m h_ma H_m / 8 - S B_a,  S = sum_m H_m hx_m^T / 8,
// whose second term is a stress on B (added to the first Piola-Kirchhoff stress). The sums
// with the +-1 base vectors h_m are additions only: mode_sums and mode_forces, one function
// each for the scalar and the batched loops, so that they round alike.
//
// mode_sums: h[m] = sum_a h_ma s[a] for the four rows of kH (18 additions).
inline void mode_sums(const double* s, double* h) {
  const double d01 = s[0] - s[1], d23 = s[2] - s[3], d45 = s[4] - s[5], d67 = s[6] - s[7];
  const double p01 = s[0] + s[1], p23 = s[2] + s[3], p45 = s[4] + s[5], p67 = s[6] + s[7];
  const double a = d01 + d67, b = d23 + d45;
  h[0] = a + b;
  h[1] = (p01 + p67) - (p23 + p45);
  h[2] = a - b;
  h[3] = (d45 + d67) - (d01 + d23);
}
// mode_forces: out[a] = sum_m h_ma H[m] (the transpose of mode_sums, 12 additions).
inline void mode_forces(const double* H, double* out) {
  const double a = H[0] + H[2], b = H[0] - H[2], c = H[1] + H[3], d = H[1] - H[3];
  out[0] = a + d;
  out[1] = c - a;
  out[2] = b - c;
  out[3] = -b - d;
  out[4] = b - d;
  out[5] = -b - c;
  out[6] = a + c;
  out[7] = d - a;
}

struct GaussTables {
  double N[8][8];      // [gp][a]
  double dN[8][8][3];  // [gp][a][k] = dN_a/dxi_k at gp
  GaussTables() {
    const double g = 1.0 / std::sqrt(3.0);
    for (int p = 0; p < 8; ++p) {
      const double q[3] = {kXi[p][0] * g, kXi[p][1] * g, kXi[p][2] * g};
      for (int a = 0; a < 8; ++a) {
        const double s[3] = {1 + kXi[a][0] * q[0], 1 + kXi[a][1] * q[1], 1 + kXi[a][2] * q[2]};
        N[p][a] = s[0] * s[1] * s[2] / 8;
        dN[p][a][0] = kXi[a][0] * s[1] * s[2] / 8;
        dN[p][a][1] = kXi[a][1] * s[0] * s[2] / 8;
        dN[p][a][2] = kXi[a][2] * s[0] * s[1] / 8;
      }
    }
  }
};
const GaussTables kGauss;

// Elements per batch of the batched loops: the SIMD width in doubles of the target the file
// is compiled for (GRIP_ARCH in CMakeLists.txt).
#if defined(__AVX512F__)
constexpr int kW = 8;
#elif defined(__AVX__)
constexpr int kW = 4;
#else
constexpr int kW = 2;
#endif

// Index of component k of element e in a batched array of n components per element.
inline size_t bat(int e, int k, int n) {
  return size_t(e / kW) * n * kW + size_t(k) * kW + e % kW;
}
inline size_t batched_size(int ne, int n) {
  return size_t((ne + kW - 1) / kW) * n * kW;
}
// Copies the n components of element e of a batched array into dst[n].
inline void unbatch(const std::vector<double>& a, int e, int n, double* dst) {
  for (int k = 0; k < n; ++k) dst[k] = a[bat(e, k, n)];
}
// Fills the padding lanes of the last batch with element ne - 1.
inline void pad_batches(std::vector<double>& a, int ne, int n) {
  if (ne == 0 || a.empty()) return;
  for (int e = ne; e % kW != 0; ++e)
    for (int k = 0; k < n; ++k) a[bat(e, k, n)] = a[bat(ne - 1, k, n)];
}

inline void gather(const std::array<int, 8>& c, const double* src, double (*dst)[3]) {
  for (int a = 0; a < 8; ++a) {
    const double* p = src + 3 * c[a];
    dst[a][0] = p[0];
    dst[a][1] = p[1];
    dst[a][2] = p[2];
  }
}

// The reference data of the one-point loops that they form in each step from the nodes'
// reference coordinates X[8][3] (not stored: 168 B per element less to read per step), with
// the same functions in the set-up, so that all of them round alike:
// the centre Jacobian Jc = sum_a X_a xi_a^T / 8,
inline void centre_jacobian(const double (*X)[3], double* Jc) {
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) {
      double s = 0;
      for (int a = 0; a < 8; ++a) s += X[a][i] * kXi[a][k];
      Jc[3 * i + k] = 0.125 * s;
    }
}
// Mc = Jc^-T = cof(Jc) / det Jc (for the characteristic length),
inline void centre_inverse_transpose(const double* Jc, double* Mc) {
  double C[9];
  t3::cof(Jc, C);
  const double id = 1.0 / (Jc[0] * C[0] + Jc[1] * C[1] + Jc[2] * C[2]);
  for (int k = 0; k < 9; ++k) Mc[k] = C[k] * id;
}
// and hx_m = sum_b h_mb X_b ([4][3], for the hourglass amplitudes and forces).
inline void hourglass_moments(const double (*X)[3], double* hx) {
  for (int j = 0; j < 3; ++j) {
    double s[8], h[4];
    for (int a = 0; a < 8; ++a) s[a] = X[a][j];
    mode_sums(s, h);
    for (int m = 0; m < 4; ++m) hx[3 * m + j] = h[m];
  }
}

// Characteristic length V/A_max from the centre Jacobian: Jc = F J0c, cof(Jc) = cof(F) cof(J0c),
// and with Mc = J0c^-T the mid-section areas are the columns of cof(F) Mc (times det J0c);
// L = 2 J / max_j |column_j(cof(F) Mc)| equals the edge for a cube (seed of the stable step).
inline double char_length(const double* C, double J, const double* Mc) {
  double CM[9];
  t3::mul(C, Mc, CM);
  double m = 0;
  for (int j = 0; j < 3; ++j)
    m = std::max(m, CM[j] * CM[j] + CM[3 + j] * CM[3 + j] + CM[6 + j] * CM[6 + j]);
  return 2.0 * J / std::sqrt(m);
}

// Stable step of one element with bulk viscosity (Abaqus 6.3.3): dt = L/c (sqrt(1+xi^2) - xi),
// xi = b1 - b2^2 (L/c) min(0, tr D).
//
// kStepMargin: L/c_d is the critical step of a uniform mesh of cubes (the 1-D alternating
// mode), but not of a mesh with free corners and edges, whose nodes carry less mass: the
// measured critical step (power iteration, tests/verification/test_stable_step.cpp) is 0.98
// (nu = 0.3), 0.89 (nu = 0.45), 0.86/0.83 (neo-Hookean K/G = 50, reduced/full) of L/c_d. The
// estimate keeps that margin so that dt_safety = 0.9 is stable on such meshes (docs/theory.md).
constexpr double kStepMargin = 0.8;
inline double element_dt(double L, double c, double trD, double b1, double b2) {
  const double xi = b1 - b2 * b2 * (L / c) * std::min(0.0, trD);
  return kStepMargin * L / c * (std::sqrt(1 + xi * xi) - xi);
}

// Bulk-viscosity Cauchy stress (a pressure): linear in tr D always, quadratic in compression.
inline double bulk_viscosity(double rho, double L, double c, double trD, double b1, double b2) {
  return rho * L * (b1 * c * trD - (trD < 0 ? b2 * b2 * L * trD * trD : 0.0));
}

}  // namespace

ElementBlock::ElementBlock(std::vector<std::array<int, 8>> conn, const double* x0,
                           Material material, ElementParams params, Prony prony)
    : conn_(std::move(conn)), material_(std::move(material)), params_(params), prony_(prony) {
  G0_ = std::visit([](const auto& m) { return m.shear_modulus(); }, material_);
  if (prony_.n > 0) {
    if (std::holds_alternative<LinearElastic>(material_))
      throw std::invalid_argument("viscoelasticity needs a hyperelastic material");
    const size_t np = size_t(num_elements()) * state_points();
    ve_state_.resize(np * prony_.stride());
    for (size_t p = 0; p < np; ++p)
      Viscoelastic<NeoHookean>::initial_state(prony_, &ve_state_[p * prony_.stride()]);
  }
  {
    // small-strain nu of the material, for the assumed-strain stabilisation
    const double I[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    double K0, Gs;
    std::visit([&](const auto& m) { m.wave_moduli(I, 1.0, K0, Gs); }, material_);
    const double nu = (3 * K0 - 2 * Gs) / (2 * (3 * K0 + Gs));
    lam_mu_ = (K0 - 2.0 / 3.0 * Gs) / Gs;
    nubar_ = nu / (1 - nu);
  }
  const int ne = num_elements();
  const bool assumed = params_.formulation == Formulation::AssumedStrain ||
                       params_.formulation == Formulation::OnePointFbar;
  const bool reduced = params_.formulation == Formulation::Reduced || assumed;
  rho_.assign(ne, params_.density);
  V0_.resize(ne);
  if (reduced) B0_.resize(batched_size(ne, 24));  // full, fbar use the Gauss-point data
  if (!reduced) Mc_.resize(batched_size(ne, 9));  // the one-point loops form it from X
  mass_weights_.assign(8 * size_t(ne), 0.0);
  if (reduced) {
    // the reference coordinates of the block's nodes (ids below the largest in conn)
    int nn = 0;
    for (const auto& c : conn_)
      for (int a : c) nn = std::max(nn, a + 1);
    X0_.assign(x0, x0 + 3 * size_t(nn));
    if (assumed)
      frame_.resize(batched_size(ne, 12));
    else
      kappa_.resize(ne);
  } else {
    gp_.resize(80 * size_t(ne));
  }
  for (int e = 0; e < ne; ++e) {
    double X[8][3];
    gather(conn_[e], x0, X);
    double V = 0, B[8][3] = {};
    for (int p = 0; p < 8; ++p) {
      double J0[9] = {}, C[9];
      for (int a = 0; a < 8; ++a)
        for (int i = 0; i < 3; ++i)
          for (int k = 0; k < 3; ++k) J0[3 * i + k] += X[a][i] * kGauss.dN[p][a][k];
      t3::cof(J0, C);
      const double d = t3::det(J0);
      V += d;
      for (int a = 0; a < 8; ++a) mass_weights_[8 * size_t(e) + a] += kGauss.N[p][a] * d;
      // grad N_a = J0^-T dN/dxi; J0^-T = C / d, so d * grad N_a = C dN/dxi
      for (int a = 0; a < 8; ++a)
        for (int j = 0; j < 3; ++j)
          B[a][j] += C[3 * j] * kGauss.dN[p][a][0] + C[3 * j + 1] * kGauss.dN[p][a][1] +
                     C[3 * j + 2] * kGauss.dN[p][a][2];
      if (!reduced) {
        double* g = &gp_[80 * size_t(e) + 10 * p];
        // J0^-1 = C^T / d
        for (int k = 0; k < 3; ++k)
          for (int j = 0; j < 3; ++j) g[3 * k + j] = C[3 * j + k] / d;
        g[9] = d;  // Gauss weight 1
      }
    }
    V0_[e] = V;
    double BB = 0;
    for (int a = 0; a < 8; ++a)
      for (int j = 0; j < 3; ++j) {
        B[a][j] /= V;
        if (reduced) B0_[bat(e, 3 * a + j, 24)] = B[a][j];
        BB += B[a][j] * B[a][j];
      }
    double Jc[9];
    centre_jacobian(X, Jc);
    if (!reduced) {
      double Mc[9];
      centre_inverse_transpose(Jc, Mc);
      for (int k = 0; k < 9; ++k) Mc_[bat(e, k, 9)] = Mc[k];
    }
    if (reduced) {
      // gamma_ia = (h_ia - (sum_b h_ib X_b) . B_a) / 8: orthogonal to every linear field, so the
      // hourglass force vanishes for rigid motion and homogeneous strain (patch test). Neither
      // gamma nor sum_b h_ib X_b is stored: the loops form hx from X (hourglass_moments) and use
      // it through mode_sums and mode_forces.
      // kappa = 16/3 s G V B:B; with s = 0.5 the xi*eta mode of a cube has the energy of a
      // fully integrated element at nu = 0 (docs/theory.md).
      if (!assumed) kappa_[e] = 16.0 / 3.0 * params_.hourglass_stiffness * G0_ * V * BB;
    }
    if (assumed) {
      // element axes: the rotation of the centre Jacobian Jc = R0 U0; half-lengths: the lengths
      // of its columns (Jc = R0 diag(a) for a rectangular box)
      double fr[12];
      t3::polar_rotation(Jc, fr);
      for (int k = 0; k < 3; ++k)
        fr[9 + k] = 1.0 / std::sqrt(Jc[k] * Jc[k] + Jc[3 + k] * Jc[3 + k] + Jc[6 + k] * Jc[6 + k]);
      for (int k = 0; k < 12; ++k) frame_[bat(e, k, 12)] = fr[k];
    }
  }
  pad_batches(B0_, ne, 24);
  pad_batches(frame_, ne, 12);
  pad_batches(Mc_, ne, 9);
}

int ElementBlock::batch_width() {
  return kW;
}

void ElementBlock::add_lumped_mass(double* mass) const {
  // row sum of the consistent mass: rho * integral(N_a dV0), integrated by 2x2x2 Gauss
  for (int e = 0; e < num_elements(); ++e)
    for (int a = 0; a < 8; ++a) mass[conn_[e][a]] += rho_[e] * mass_weights_[8 * size_t(e) + a];
}

void ElementBlock::release_setup_data() {
  mass_weights_.clear();
  mass_weights_.shrink_to_fit();
}

namespace {

// The stabilisation of the one-point loops (their template parameter kStab): `reduced`'s
// Flanagan-Belytschko stiffness, `assumed_strain`'s ASQBI energy, `one_point_fbar`'s
// mean-dilatation energy.
constexpr int kFlanaganBelytschko = 0, kAsqbi = 1, kMeanDilatation = 2;

// Row of kH of the hourglass mode that does not depend on xi_m (m = 0, 1, 2): eta*zeta,
// zeta*xi, xi*eta; row 3 is xi*eta*zeta.
constexpr int kModeWithout[3] = {1, 2, 0};

// The strains linear in xi_l that both stabilisations below read from the amplitudes ql (element
// axes), with k, j the other two directions: the bending modes' normal strains
// e_kk = ql_(xi_k xi_l),k / a_k and e_jj = ql_(xi_j xi_l),j / a_j, and the twist g = 2 e_kj;
// mk and mj are the rows of the modes xi_j xi_l and xi_k xi_l.
struct LinearGroup {
  int k, j, mk, mj;
  double ekk, ejj, g;
};
inline LinearGroup linear_group(const double (*ql)[3], const double* ia, int l) {
  const int k = (l + 1) % 3, j = (l + 2) % 3;
  const int mk = kModeWithout[k], mj = kModeWithout[j];
  return {
      k, j, mk, mj, ql[mj][k] * ia[k], ql[mk][j] * ia[j], ql[mk][k] * ia[j] + ql[mj][j] * ia[k]};
}

// Assumed-strain stabilisation (docs/theory.md section 3). ql[4][3]: the hourglass amplitudes
// in the element axes, ia: 1/a_k, V: volume, mu, lam: current Lame moduli, nub = nu/(1-nu).
// Returns the hourglass energy and sets Ql = dE/dql.
inline double assumed_strain_hourglass(const double (*ql)[3], const double* ia, double V, double mu,
                                       double lam, double nub, double (*Ql)[3]) {
  double E = 0;
  const double c = V * (1.0 / 3.0);  // integral of xi_l^2 dV
  for (int m = 0; m < 4; ++m) Ql[m][0] = Ql[m][1] = Ql[m][2] = 0.0;
  for (int l = 0; l < 3; ++l) {
    // strain linear in xi_l: normal terms of the two bending modes, the Poisson term
    // e_ll = -nub (e_kk + e_jj) (no e_ll from the nodes), the shear g = 2 e_kj of the twist
    // modes; the shears e_kl, e_jl (parasitic in bending) are left out
    const auto [k, j, mk, mj, ekk, ejj, g] = linear_group(ql, ia, l);
    const double ell = -nub * (ekk + ejj);
    const double tr = ekk + ejj + ell;
    const double skk = lam * tr + 2 * mu * ekk, sjj = lam * tr + 2 * mu * ejj,
                 sll = lam * tr + 2 * mu * ell;
    E += 0.5 * c * (skk * ekk + sjj * ejj + sll * ell + mu * g * g);
    Ql[mj][k] += c * (skk - nub * sll) * ia[k];
    Ql[mk][j] += c * (sjj - nub * sll) * ia[j];
    Ql[mk][k] += c * mu * g * ia[j];
    Ql[mj][j] += c * mu * g * ia[k];
  }
  // xi*eta*zeta mode: bilinear normal strains, deviatoric energy only (no volumetric locking):
  // mu int |dev e|^2 dV = mu (2/3) (V/9) sum_k (q_k / a_k)^2
  const double c4 = mu * V * (2.0 / 27.0);
  for (int k = 0; k < 3; ++k) {
    const double e4 = ql[3][k] * ia[k];
    E += c4 * e4 * e4;
    Ql[3][k] = 2 * c4 * e4 * ia[k];
  }
  return E;
}

// The hourglass energy of the mean-dilatation element (B-bar, the small-strain F-bar) at unit
// shear modulus, in element axes: mu int |dev e|^2 dV of the modes' whole compatible strain
// (no Poisson term, parasitic shears kept; the volume strain's mean is the 1-point one). Linear
// in xi_l: e_kk = ql_(xi_k xi_l),k / a_k, e_jj = ql_(xi_j xi_l),j / a_j, the twist g_kj as in
// assumed_strain_hourglass, the shears g_lk = ql_(xi_k xi_l),l / a_k, g_lj = ql_(xi_j xi_l),l /
// a_j; xi eta zeta: e_k = ql_k / a_k (bilinear) and its shears ql_k / a_j (j != k). On a
// parallelepiped, 1 point + this energy is the B-bar stiffness (docs/theory.md section 3).
inline double mean_dilatation_hourglass(const double (*ql)[3], const double* ia, double V,
                                        double (*Ql)[3]) {
  double E = 0;
  const double c = V * (1.0 / 3.0);  // integral of xi_l^2 dV
  for (int m = 0; m < 4; ++m) Ql[m][0] = Ql[m][1] = Ql[m][2] = 0.0;
  for (int l = 0; l < 3; ++l) {
    const auto [k, j, mk, mj, ekk, ejj, g] = linear_group(ql, ia, l);
    const double glk = ql[mj][l] * ia[k], glj = ql[mk][l] * ia[j];
    const double tr3 = (ekk + ejj) * (1.0 / 3.0);
    // mu |dev e|^2 = mu [(ekk - tr3)^2 + (ejj - tr3)^2 + tr3^2 + (g^2 + glk^2 + glj^2) / 2]
    const double dk = ekk - tr3, dj = ejj - tr3;
    E += c * (dk * dk + dj * dj + tr3 * tr3 + 0.5 * (g * g + glk * glk + glj * glj));
    // d/d ekk of c (dk^2 + dj^2 + tr3^2) is 2 c dk (the deviator's derivative), likewise ejj
    Ql[mj][k] += 2 * c * dk * ia[k];
    Ql[mk][j] += 2 * c * dj * ia[j];
    Ql[mk][k] += c * g * ia[j];
    Ql[mj][j] += c * g * ia[k];
    Ql[mj][l] += c * glk * ia[k];
    Ql[mk][l] += c * glj * ia[j];
  }
  // xi*eta*zeta: mu (V/9) [(2/3) sum_k e_k^2 + (1/2) sum_{k != j} (ql_k / a_j)^2]
  const double c4 = V * (1.0 / 9.0);
  for (int k = 0; k < 3; ++k) {
    const double e4 = ql[3][k] * ia[k];
    const double s1 = ql[3][k] * ia[(k + 1) % 3], s2 = ql[3][k] * ia[(k + 2) % 3];
    E += c4 * (2.0 / 3.0 * e4 * e4 + 0.5 * (s1 * s1 + s2 * s2));
    Ql[3][k] = c4 * (4.0 / 3.0 * e4 * ia[k] + s1 * ia[(k + 1) % 3] + s2 * ia[(k + 2) % 3]);
  }
  return E;
}

// M = R0 sum_m Ql_m x ql_m: the moment of the hourglass forces Ql_m about the amplitudes ql_m
// (element axes), turned to the reference axes by the rotation R0 (the first 9 values of fr)
inline void moment_of_modes(const double* fr, const double (*Ql)[3], const double (*ql)[3],
                            double* M) {
  double m[3] = {0, 0, 0};
  for (int k = 0; k < 4; ++k) {
    m[0] += Ql[k][1] * ql[k][2] - Ql[k][2] * ql[k][1];
    m[1] += Ql[k][2] * ql[k][0] - Ql[k][0] * ql[k][2];
    m[2] += Ql[k][0] * ql[k][1] - Ql[k][1] * ql[k][0];
  }
  for (int i = 0; i < 3; ++i) M[i] = fr[3 * i] * m[0] + fr[3 * i + 1] * m[1] + fr[3 * i + 2] * m[2];
}

// On the lane loops: their iterations are independent (GCC: no dependence to prove; not
// `omp simd`, whose privatised copies of the per-lane arrays GCC 12 cannot vectorise).
#if defined(__clang__)
#define GRIP_SIMD _Pragma("clang loop vectorize(enable)")
#elif defined(__GNUC__)
#define GRIP_SIMD _Pragma("GCC ivdep")
#else
#define GRIP_SIMD
#endif

// x^(-1/3) in arithmetic the compiler vectorises (the libm cbrt is a call per value): x is
// scaled by 8 or 1/8 into [2^-1.5, 2^1.5] (exact), a degree-6 polynomial in x - 1 (relative
// error below 2.9e-3, a least-squares fit), then three Newton steps y += y (1 - x y^3) / 3
// (error 2 e^2 each: 1.6e-5, 5.2e-10, 5e-19, i.e. rounding: within 2 ulp of 1 / cbrt(x)).
// Outside [2^-4.5, 2^4.5] (and for 0, negative, inf, nan) sets `fallback`: the caller then
// takes 1 / std::cbrt(x) for that lane. Branch-free (selects, and `|` where `&&` would be a
// branch), with a 64-bit flag like the lanes: GCC vectorises the lane loop of inv_cbrt_batch.
inline double inv_cbrt_lane(double x, long long& fallback) {
  constexpr double lo = 0.35355339059327373, hi = 2.8284271247461903;  // 2^-1.5, 2^1.5
  const bool small = (x < lo), large = (x > hi);
  const double xs = small ? 8.0 * x : (large ? 0.125 * x : x);
  const double s = small ? 2.0 : (large ? 0.5 : 1.0);
  fallback = !(xs >= lo) | !(xs <= hi);
  const double t = xs - 1.0;
  double y = 0.022452458825380529;
  y = y * t - 0.11010487312828175;
  y = y * t + 0.20624987331642375;
  y = y * t - 0.21452035267753877;
  y = y * t + 0.21677869855084203;
  y = y * t - 0.32726759179460618;
  y = y * t + 1.0000167202680044;
  for (int it = 0; it < 3; ++it) y += y * (1.0 - xs * y * y * y) * (1.0 / 3.0);
  return s * y;
}

// The materials whose stress is a function of F alone: their reduced and assumed_strain
// elements run in batches (reduced_forces_batched). Any other material, e.g. one with internal
// state per integration point, runs in the scalar per-element loop (reduced_forces) until its
// state is stored in the batched layout; listed by name so that a new model is scalar by default.
template <class M>
constexpr bool kBatchedLoop = std::is_same_v<M, LinearElastic> || std::is_same_v<M, NeoHookean> ||
                              std::is_same_v<M, MooneyRivlin>;

// y[l] = x[l]^(-1/3) for the W lanes of a batch.
inline void inv_cbrt_batch(const double* x, double* y) {
  long long fb[kW];
  GRIP_SIMD
  for (int l = 0; l < kW; ++l) y[l] = inv_cbrt_lane(x[l], fb[l]);
  long long any = 0;
  for (int l = 0; l < kW; ++l) any |= fb[l];
  if (any)
    for (int l = 0; l < kW; ++l)
      if (fb[l]) y[l] = 1.0 / std::cbrt(x[l]);
}

}  // namespace

template <int kStab, class Mat>
ElementStepResult ElementBlock::reduced_forces(const Mat& mat, const double* u, const double* v,
                                               double* f, bool energies) const {
  constexpr bool kAssumedStrain = kStab != kFlanaganBelytschko;  // co-rotational stabilisation
  ElementStepResult r;
  const double b1 = params_.bv_linear, b2 = params_.bv_quadratic;
  const int ne = num_elements();
  for (int e = 0; e < ne; ++e) {
    const auto& c = conn_[e];
    double B[24], hx[12], Mc[9], Jc[9], X[8][3];
    unbatch(B0_, e, 24, B);
    gather(c, X0_.data(), X);
    hourglass_moments(X, hx);
    centre_jacobian(X, Jc);
    centre_inverse_transpose(Jc, Mc);
    double ue[8][3], ve[8][3];
    gather(c, u, ue);
    gather(c, v, ve);
    double Du[9] = {}, Fd[9] = {}, F[9];  // Du = grad u = F - I
    for (int a = 0; a < 8; ++a)
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
          Du[3 * i + j] += ue[a][i] * B[3 * a + j];
          Fd[3 * i + j] += ve[a][i] * B[3 * a + j];
        }
    for (int k = 0; k < 9; ++k) F[k] = (k % 4 == 0 ? 1.0 : 0.0) + Du[k];
    // hourglass amplitudes q_m = sum_a gamma_ma u_a = (sum_a h_ma u_a - Du hx_m) / 8
    double qa[4][3];
    for (int i = 0; i < 3; ++i) {
      double s[8], hu[4];
      for (int a = 0; a < 8; ++a) s[a] = ue[a][i];
      mode_sums(s, hu);
      for (int m = 0; m < 4; ++m)
        qa[m][i] = 0.125 * (hu[m] - (Du[3 * i] * hx[3 * m] + Du[3 * i + 1] * hx[3 * m + 1] +
                                     Du[3 * i + 2] * hx[3 * m + 2]));
    }
    double C[9];
    t3::cof(F, C);
    const double J = F[0] * C[0] + F[1] * C[1] + F[2] * C[2];
    if (!(J > 0.0)) {
      if (r.inverted < 0) {
        r.inverted = e;
        r.inverted_J = J;
      }
      continue;
    }
    // one cube root per element: J^-2/3 serves the stress, the wave speed and the energy
    const double Jm23 = kHasSplit<Mat> ? 1.0 / std::cbrt(J * J) : 1.0;
    double P[9], w_ve = 0;
    if constexpr (kHasSplit<Mat>) {
      mat.pk1_iso(F, C, J, Jm23, P);
      if constexpr (kIsViscoelastic<Mat>) {
        double d = 0;
        w_ve = mat.relax(e, F, C, J, P, d);
        r.viscoelastic_dissipation += V0_[e] * d;
      }
      const double p = mat.dU(J);
      for (int k = 0; k < 9; ++k) P[k] += p * C[k];
    } else {
      mat.pk1(F, C, J, P);
    }
    double Kt, Gt;
    mat.wave_moduli(F, J, Jm23, Kt, Gt);
    const double rho = rho_[e] / J;
    const double cd = std::sqrt((Kt + 4.0 / 3.0 * Gt) / rho);
    const double trD = t3::ddot(Fd, C) / J;  // tr(Fdot F^-1)
    const double L = char_length(C, J, Mc);
    const double dt = element_dt(L, cd, trD, b1, b2);
    if (dt < r.dt_min) {
      r.dt_min = dt;
      r.dt_element = e;
    }
    const double q = bulk_viscosity(rho, L, cd, trD, b1, b2);
    r.viscous_power += q * trD * J * V0_[e];
    const double V = V0_[e];
    for (int k = 0; k < 9; ++k) P[k] = V * (P[k] + q * C[k]);  // J sigma_bv F^-T = q cof(F)
    double ehg = 0;
    double Hm[4][3];  // the modes' forces H_m / 8: f_a += sum_m gamma_ma H_m
    if constexpr (kAssumedStrain) {
      // co-rotational: T = R R0 maps the element axes to the current axes (F = R U)
      double R[9], T[9], ql[4][3], Ql[4][3];
      t3::polar_rotation(F, R);
      double fr[12];
      unbatch(frame_, e, 12, fr);
      t3::mul(R, fr, T);
      for (int m = 0; m < 4; ++m)
        for (int k = 0; k < 3; ++k)
          ql[m][k] = T[k] * qa[m][0] + T[3 + k] * qa[m][1] + T[6 + k] * qa[m][2];
      // E_hg = G_t(F) Ehat(ql): Ehat at unit shear modulus with the small-strain nu of the
      // material (lambda / mu and nubar fixed), G_t the current shear modulus
      double dG[9];
      const double G = mat.shear_tangent(F, C, J, Jm23, dG);
      const double Ehat = kStab == kMeanDilatation
                              ? mean_dilatation_hourglass(ql, fr + 9, V, Ql)
                              : assumed_strain_hourglass(ql, fr + 9, V, 1.0, lam_mu_, nubar_, Ql);
      ehg = G * Ehat;
      for (int m = 0; m < 4; ++m)
        for (int k = 0; k < 3; ++k) Ql[m][k] *= G;
      // the variation of R: dE = sum_m Ql_m . T^T dq_m + M . w with R^T dR = skew(w),
      // M = sum_m (R0 Ql_m) x (R^T q_m), and w = Y^-1 axial(R^T dF - dF^T R), Y = tr(U) I - U,
      // U = R^T F; so the second term is (R skew(Y^-1 M)) : dF, a stress on B (theory.md 3).
      // R^T q_m = R0 ql_m, and a rotation carries cross products: M = R0 sum_m Ql_m x ql_m
      double M[3];
      moment_of_modes(fr, Ql, ql, M);
      double U[9], Y[9], Yc[9];
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
          U[3 * i + j] = R[i] * F[j] + R[3 + i] * F[3 + j] + R[6 + i] * F[6 + j];
      const double trU = U[0] + U[4] + U[8];
      for (int k = 0; k < 9; ++k)
        Y[k] = (k % 4 == 0 ? trU : 0.0) - 0.5 * (U[k] + U[3 * (k % 3) + k / 3]);
      t3::cof(Y, Yc);  // Y symmetric: Y^-1 = cof(Y) / det Y
      const double dY = Y[0] * Yc[0] + Y[1] * Yc[1] + Y[2] * Yc[2];
      const double idY = 1.0 / dY;
      double w[3];
      for (int i = 0; i < 3; ++i)
        w[i] = (Yc[3 * i] * M[0] + Yc[3 * i + 1] * M[1] + Yc[3 * i + 2] * M[2]) * idY;
      const double W[9] = {0, -w[2], w[1], w[2], 0, -w[0], -w[1], w[0], 0};
      double Z[9];
      t3::mul(R, W, Z);
      for (int k = 0; k < 9; ++k) P[k] += Z[k] + Ehat * dG[k];  // and the variation of G_t(F)
      for (int m = 0; m < 4; ++m)
        for (int i = 0; i < 3; ++i)
          Hm[m][i] =
              0.125 * (T[3 * i] * Ql[m][0] + T[3 * i + 1] * Ql[m][1] + T[3 * i + 2] * Ql[m][2]);
    } else {
      const double kap = kappa_[e];
      for (int m = 0; m < 4; ++m) {
        ehg += qa[m][0] * qa[m][0] + qa[m][1] * qa[m][1] + qa[m][2] * qa[m][2];
        for (int i = 0; i < 3; ++i) Hm[m][i] = 0.125 * (kap * qa[m][i]);
      }
      ehg *= 0.5 * kap;
    }
    // f_a = P B_a + sum_m gamma_ma H_m = (P - S) B_a + sum_m h_ma H_m / 8, S = sum_m H_m hx_m^T / 8
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        P[3 * i + j] -=
            Hm[0][i] * hx[j] + Hm[1][i] * hx[3 + j] + Hm[2][i] * hx[6 + j] + Hm[3][i] * hx[9 + j];
    double fe[8][3];
    for (int i = 0; i < 3; ++i) {
      const double Hi[4] = {Hm[0][i], Hm[1][i], Hm[2][i], Hm[3][i]};
      double hf[8];
      mode_forces(Hi, hf);
      for (int a = 0; a < 8; ++a)
        fe[a][i] =
            P[3 * i] * B[3 * a] + P[3 * i + 1] * B[3 * a + 1] + P[3 * i + 2] * B[3 * a + 2] + hf[a];
    }
    for (int a = 0; a < 8; ++a) {
      double* p = f + 3 * c[a];
      p[0] -= fe[a][0];
      p[1] -= fe[a][1];
      p[2] -= fe[a][2];
    }
    if (energies) {
      if constexpr (kHasSplit<Mat>)
        r.strain_energy += V * (mat.energy_iso(F, Jm23) + mat.U(J) + w_ve);
      else
        r.strain_energy += V * mat.energy(F);
      r.hourglass_energy += ehg;
    }
  }
  return r;
}

// The loop of reduced_forces in batches of kW elements, structure of arrays: a batch's nodal
// values are gathered into [8][3][kW] arrays, F, the stress, the stable step and the hourglass
// forces are computed in loops over the lanes (innermost, independent: the compiler emits packed
// SIMD code for them, the material's inline functions included), and the forces are scattered,
// the inverted elements found and the reductions (stable step, dissipation, energies) summed
// lane by lane in element order. Each element's arithmetic is that of reduced_forces, in the
// same order; only contractions into fused multiply-adds and J^-2/3 (inv_cbrt_lane, within
// 2 ulp of 1 / cbrt) round differently. The last batch is padded with the last element (its
// lanes are computed and dropped).
template <int kStab, class Mat>
ElementStepResult ElementBlock::reduced_forces_batched(const Mat& mat, const double* u,
                                                       const double* v, double* f,
                                                       bool energies) const {
  constexpr bool kAssumedStrain = kStab != kFlanaganBelytschko;  // co-rotational stabilisation
  ElementStepResult r;
  const double b1 = params_.bv_linear, b2 = params_.bv_quadratic;
  const double lam_mu = lam_mu_, nubar = nubar_;
  const int ne = num_elements();
  const int nb = (ne + kW - 1) / kW;
  for (int b = 0; b < nb; ++b) {
    const int e0 = b * kW;
    const int nl = std::min(kW, ne - e0);
    const double* B = &B0_[size_t(b) * 24 * kW];  // [24][kW]
    alignas(64) double ue[8][3][kW], ve[8][3][kW], Xe[8][3][kW];
    alignas(64) double rho0[kW], V[kW], kap[kW];
    for (int l = 0; l < kW; ++l) {
      const int e = std::min(e0 + l, ne - 1);
      const auto& c = conn_[e];
      for (int a = 0; a < 8; ++a) {
        const double* pu = u + 3 * c[a];
        const double* pv = v + 3 * c[a];
        const double* px = &X0_[3 * size_t(c[a])];
        for (int i = 0; i < 3; ++i) {
          ue[a][i][l] = pu[i];
          ve[a][i][l] = pv[i];
          Xe[a][i][l] = px[i];
        }
      }
      rho0[l] = rho_[e];
      V[l] = V0_[e];
      kap[l] = kAssumedStrain ? 0.0 : kappa_[e];
    }
    // hx_m and Jc^-T from the reference coordinates (as reduced_forces)
    alignas(64) double hxb[12 * kW], Mc[9 * kW];  // [12][kW], [9][kW]
    GRIP_SIMD
    for (int l = 0; l < kW; ++l) {
      double Xl[8][3], hxl[12], Jcl[9], Mcl[9];
      for (int a = 0; a < 8; ++a)
        for (int i = 0; i < 3; ++i) Xl[a][i] = Xe[a][i][l];
      hourglass_moments(Xl, hxl);
      centre_jacobian(Xl, Jcl);
      centre_inverse_transpose(Jcl, Mcl);
      for (int k = 0; k < 12; ++k) hxb[k * kW + l] = hxl[k];
      for (int k = 0; k < 9; ++k) Mc[k * kW + l] = Mcl[k];
    }
    alignas(64) double Du[9][kW], F[9][kW], Fd[9][kW];  // Du = grad u = F - I
    for (int k = 0; k < 9; ++k) {
      GRIP_SIMD
      for (int l = 0; l < kW; ++l) {
        Du[k][l] = 0.0;
        Fd[k][l] = 0.0;
      }
    }
    for (int a = 0; a < 8; ++a)
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
          GRIP_SIMD
          for (int l = 0; l < kW; ++l) {
            Du[3 * i + j][l] += ue[a][i][l] * B[(3 * a + j) * kW + l];
            Fd[3 * i + j][l] += ve[a][i][l] * B[(3 * a + j) * kW + l];
          }
        }
    for (int k = 0; k < 9; ++k) {
      GRIP_SIMD
      for (int l = 0; l < kW; ++l) F[k][l] = (k % 4 == 0 ? 1.0 : 0.0) + Du[k][l];
    }
    // hourglass amplitudes q_m = (sum_a h_ma u_a - Du hx_m) / 8 (as reduced_forces)
    alignas(64) double qa[4][3][kW];
    for (int i = 0; i < 3; ++i) {
      GRIP_SIMD
      for (int l = 0; l < kW; ++l) {
        double sl[8], hu[4];
        for (int a = 0; a < 8; ++a) sl[a] = ue[a][i][l];
        mode_sums(sl, hu);
        for (int m = 0; m < 4; ++m)
          qa[m][i][l] = 0.125 * (hu[m] - (Du[3 * i][l] * hxb[(3 * m) * kW + l] +
                                          Du[3 * i + 1][l] * hxb[(3 * m + 1) * kW + l] +
                                          Du[3 * i + 2][l] * hxb[(3 * m + 2) * kW + l]));
      }
    }
    alignas(64) double C[9][kW], J[kW], JJ[kW], Jm23[kW];
    GRIP_SIMD
    for (int l = 0; l < kW; ++l) {
      double Fl[9], Cl[9];
      for (int k = 0; k < 9; ++k) Fl[k] = F[k][l];
      t3::cof(Fl, Cl);
      for (int k = 0; k < 9; ++k) C[k][l] = Cl[k];
      J[l] = Fl[0] * Cl[0] + Fl[1] * Cl[1] + Fl[2] * Cl[2];
      JJ[l] = J[l] * J[l];
    }
    // one cube root per element: J^-2/3 serves the stress, the wave speed and the energy
    if constexpr (kHasSplit<Mat>) {
      inv_cbrt_batch(JJ, Jm23);
    } else {
      for (int l = 0; l < kW; ++l) Jm23[l] = 1.0;
    }
    // stress (times V, with the bulk viscosity), stable step, dissipation rate
    alignas(64) double P[9][kW], dt[kW], power[kW];
    GRIP_SIMD
    for (int l = 0; l < kW; ++l) {
      double Fl[9], Cl[9], Fdl[9], Pl[9], Ml[9];
      for (int k = 0; k < 9; ++k) {
        Fl[k] = F[k][l];
        Cl[k] = C[k][l];
        Fdl[k] = Fd[k][l];
        Ml[k] = Mc[k * kW + l];
      }
      const double Jl = J[l];
      if constexpr (kHasSplit<Mat>) {
        mat.pk1_iso(Fl, Cl, Jl, Jm23[l], Pl);
        const double p = mat.dU(Jl);
        for (int k = 0; k < 9; ++k) Pl[k] += p * Cl[k];
      } else {
        mat.pk1(Fl, Cl, Jl, Pl);
      }
      double Kt, Gt;
      mat.wave_moduli(Fl, Jl, Jm23[l], Kt, Gt);
      const double rho = rho0[l] / Jl;
      const double cd = std::sqrt((Kt + 4.0 / 3.0 * Gt) / rho);
      const double trD = t3::ddot(Fdl, Cl) / Jl;  // tr(Fdot F^-1)
      const double L = char_length(Cl, Jl, Ml);
      dt[l] = element_dt(L, cd, trD, b1, b2);
      const double q = bulk_viscosity(rho, L, cd, trD, b1, b2);
      power[l] = q * trD * Jl * V[l];
      for (int k = 0; k < 9; ++k) P[k][l] = V[l] * (Pl[k] + q * Cl[k]);  // q cof(F): bulk visc.
    }
    alignas(64) double ehg[kW];
    alignas(64) double Hm[4][3][kW];  // the modes' forces H_m / 8 (as reduced_forces)
    if constexpr (kAssumedStrain) {
      // polar decomposition F = R U, lane by lane as t3::polar_rotation: a lane stops updating
      // at the iteration where t3::polar_rotation stops; inverted lanes are not iterated
      alignas(64) double R[9][kW];
      alignas(64) long long done[kW];  // 0 or 1, 64 bits wide like the lanes it selects
      for (int l = 0; l < kW; ++l) done[l] = !(J[l] > 0.0);
      for (int k = 0; k < 9; ++k)
        for (int l = 0; l < kW; ++l) R[k][l] = F[k][l];
      for (int it = 0; it < 30; ++it) {
        alignas(64) double Rc[9][kW], d[kW], ad[kW], z[kW];
        GRIP_SIMD
        for (int l = 0; l < kW; ++l) {
          double Rl[9], Cl[9];
          for (int k = 0; k < 9; ++k) Rl[k] = R[k][l];
          t3::cof(Rl, Cl);
          for (int k = 0; k < 9; ++k) Rc[k][l] = Cl[k];
          d[l] = Rl[0] * Cl[0] + Rl[1] * Cl[1] + Rl[2] * Cl[2];
          ad[l] = std::abs(d[l]);
        }
        if (it == 0 && kHasSplit<Mat>) {
          // R = F: |det R|^-1/3 = sqrt(J^-2/3), from the stress's cube root (the lanes with
          // J <= 0 are not iterated)
          GRIP_SIMD
          for (int l = 0; l < kW; ++l) z[l] = std::sqrt(Jm23[l]);
        } else if (it < 2) {
          inv_cbrt_batch(ad, z);
        } else {
          for (int l = 0; l < kW; ++l) z[l] = 1.0;
        }
        // the update (into Rn, with its change), then a select per lane, then the lanes' flags:
        // three branch-free loops the compiler vectorises (one loop with the select and the
        // count was not)
        alignas(64) double Rn[9][kW], change[kW];
        GRIP_SIMD
        for (int l = 0; l < kW; ++l) {
          const double izd = 1.0 / (z[l] * d[l]);  // one division, as t3::polar_rotation
          double c2 = 0;
          for (int k = 0; k < 9; ++k) {
            const double rk = 0.5 * (z[l] * R[k][l] + Rc[k][l] * izd);
            c2 += (rk - R[k][l]) * (rk - R[k][l]);
            Rn[k][l] = rk;
          }
          change[l] = c2;
        }
        for (int k = 0; k < 9; ++k) {
          GRIP_SIMD
          for (int l = 0; l < kW; ++l) R[k][l] = done[l] ? R[k][l] : Rn[k][l];
        }
        long long ndone = 0;
        for (int l = 0; l < kW; ++l) {
          done[l] = done[l] | (change[l] < 1e-16);
          ndone += done[l];
        }
        if (ndone == kW) break;
      }
      const double* frb = &frame_[size_t(b) * 12 * kW];  // [12][kW]
      GRIP_SIMD
      for (int l = 0; l < kW; ++l) {
        double Rl[9], fr[12], T[9], Fl[9], Cl[9], ql[4][3], Ql[4][3];
        for (int k = 0; k < 9; ++k) {
          Rl[k] = R[k][l];
          Fl[k] = F[k][l];
          Cl[k] = C[k][l];
        }
        for (int k = 0; k < 12; ++k) fr[k] = frb[k * kW + l];
        // co-rotational: T = R R0 maps the element axes to the current axes
        t3::mul(Rl, fr, T);
        for (int m = 0; m < 4; ++m)
          for (int k = 0; k < 3; ++k)
            ql[m][k] = T[k] * qa[m][0][l] + T[3 + k] * qa[m][1][l] + T[6 + k] * qa[m][2][l];
        double dG[9];
        const double G = mat.shear_tangent(Fl, Cl, J[l], Jm23[l], dG);
        const double Ehat =
            kStab == kMeanDilatation
                ? mean_dilatation_hourglass(ql, fr + 9, V[l], Ql)
                : assumed_strain_hourglass(ql, fr + 9, V[l], 1.0, lam_mu, nubar, Ql);
        ehg[l] = G * Ehat;
        for (int m = 0; m < 4; ++m)
          for (int k = 0; k < 3; ++k) Ql[m][k] *= G;
        // the variation of R (reduced_forces)
        double M[3];
        moment_of_modes(fr, Ql, ql, M);
        double U[9], Y[9], Yc[9];
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j)
            U[3 * i + j] = Rl[i] * Fl[j] + Rl[3 + i] * Fl[3 + j] + Rl[6 + i] * Fl[6 + j];
        const double trU = U[0] + U[4] + U[8];
        for (int k = 0; k < 9; ++k)
          Y[k] = (k % 4 == 0 ? trU : 0.0) - 0.5 * (U[k] + U[3 * (k % 3) + k / 3]);
        t3::cof(Y, Yc);
        const double dY = Y[0] * Yc[0] + Y[1] * Yc[1] + Y[2] * Yc[2];
        const double idY = 1.0 / dY;
        double w[3];
        for (int i = 0; i < 3; ++i)
          w[i] = (Yc[3 * i] * M[0] + Yc[3 * i + 1] * M[1] + Yc[3 * i + 2] * M[2]) * idY;
        const double W[9] = {0, -w[2], w[1], w[2], 0, -w[0], -w[1], w[0], 0};
        double Zl[9];
        t3::mul(Rl, W, Zl);
        for (int k = 0; k < 9; ++k) P[k][l] += Zl[k] + Ehat * dG[k];  // and the variation of G_t
        for (int m = 0; m < 4; ++m)
          for (int i = 0; i < 3; ++i)
            Hm[m][i][l] =
                0.125 * (T[3 * i] * Ql[m][0] + T[3 * i + 1] * Ql[m][1] + T[3 * i + 2] * Ql[m][2]);
      }
    } else {
      GRIP_SIMD
      for (int l = 0; l < kW; ++l) {
        double e2 = 0;
        for (int m = 0; m < 4; ++m) {
          e2 += qa[m][0][l] * qa[m][0][l] + qa[m][1][l] * qa[m][1][l] + qa[m][2][l] * qa[m][2][l];
          for (int i = 0; i < 3; ++i) Hm[m][i][l] = 0.125 * (kap[l] * qa[m][i][l]);
        }
        ehg[l] = e2 * (0.5 * kap[l]);
      }
    }
    // f_a = (P - S) B_a + sum_m h_ma H_m / 8, S = sum_m H_m hx_m^T / 8 (as reduced_forces)
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        GRIP_SIMD
        for (int l = 0; l < kW; ++l)
          P[3 * i + j][l] -= Hm[0][i][l] * hxb[j * kW + l] + Hm[1][i][l] * hxb[(3 + j) * kW + l] +
                             Hm[2][i][l] * hxb[(6 + j) * kW + l] +
                             Hm[3][i][l] * hxb[(9 + j) * kW + l];
      }
    alignas(64) double fe[8][3][kW];
    for (int i = 0; i < 3; ++i) {
      GRIP_SIMD
      for (int l = 0; l < kW; ++l) {
        const double Hi[4] = {Hm[0][i][l], Hm[1][i][l], Hm[2][i][l], Hm[3][i][l]};
        double hf[8];
        mode_forces(Hi, hf);
        for (int a = 0; a < 8; ++a)
          fe[a][i][l] = P[3 * i][l] * B[(3 * a) * kW + l] +
                        P[3 * i + 1][l] * B[(3 * a + 1) * kW + l] +
                        P[3 * i + 2][l] * B[(3 * a + 2) * kW + l] + hf[a];
      }
    }
    alignas(64) double W[kW];
    if (energies) {
      GRIP_SIMD
      for (int l = 0; l < kW; ++l) {
        double Fl[9];
        for (int k = 0; k < 9; ++k) Fl[k] = F[k][l];
        if constexpr (kHasSplit<Mat>)
          W[l] = V[l] * (mat.energy_iso(Fl, Jm23[l]) + mat.U(J[l]));
        else
          W[l] = V[l] * mat.energy(Fl);
      }
    }
    // scatter and reductions, element by element as reduced_forces
    for (int l = 0; l < nl; ++l) {
      const int e = e0 + l;
      if (!(J[l] > 0.0)) {
        if (r.inverted < 0) {
          r.inverted = e;
          r.inverted_J = J[l];
        }
        continue;
      }
      if (dt[l] < r.dt_min) {
        r.dt_min = dt[l];
        r.dt_element = e;
      }
      r.viscous_power += power[l];
      const auto& c = conn_[e];
      for (int a = 0; a < 8; ++a) {
        double* p = f + 3 * c[a];
        p[0] -= fe[a][0][l];
        p[1] -= fe[a][1][l];
        p[2] -= fe[a][2][l];
      }
      if (energies) {
        r.strain_energy += W[l];
        r.hourglass_energy += ehg[l];
      }
    }
  }
  return r;
}

template <class Mat>
ElementStepResult ElementBlock::full_forces(const Mat& mat, const double* u, const double* v,
                                            double* f, bool energies, bool fbar) const {
  ElementStepResult r;
  const double b1 = params_.bv_linear, b2 = params_.bv_quadratic;
  const int ne = num_elements();
  for (int e = 0; e < ne; ++e) {
    const auto& c = conn_[e];
    double Mc[9];
    unbatch(Mc_, e, 9, Mc);
    double ue[8][3], ve[8][3];
    gather(c, u, ue);
    gather(c, v, ve);
    // Centre values: F_c = I + G_c Mc^T with G_c = sum_a u_a (x) xi_a / 8.
    double Gc[9] = {}, Gdc[9] = {};
    for (int a = 0; a < 8; ++a)
      for (int i = 0; i < 3; ++i)
        for (int k = 0; k < 3; ++k) {
          Gc[3 * i + k] += ue[a][i] * kXi[a][k] * 0.125;
          Gdc[3 * i + k] += ve[a][i] * kXi[a][k] * 0.125;
        }
    double Fc[9], Fdc[9], Cc[9];
    t3::mul_bt(Gc, Mc, Fc);
    t3::mul_bt(Gdc, Mc, Fdc);
    Fc[0] += 1;
    Fc[4] += 1;
    Fc[8] += 1;
    t3::cof(Fc, Cc);
    const double Jc = Fc[0] * Cc[0] + Fc[1] * Cc[1] + Fc[2] * Cc[2];
    if (!(Jc > 0.0)) {
      if (r.inverted < 0) r.inverted = e, r.inverted_J = Jc;
      continue;
    }
    double Kt, Gt;
    mat.wave_moduli(Fc, Jc, Kt, Gt);
    const double rho = rho_[e] / Jc;
    const double cd = std::sqrt((Kt + 4.0 / 3.0 * Gt) / rho);
    const double trD = t3::ddot(Fdc, Cc) / Jc;
    const double L = char_length(Cc, Jc, Mc);
    const double dt = element_dt(L, cd, trD, b1, b2);
    if (dt < r.dt_min) r.dt_min = dt, r.dt_element = e;
    const double q = bulk_viscosity(rho, L, cd, trD, b1, b2);
    r.viscous_power += q * trD * Jc * V0_[e];

    // Pass 1: F, cof F and J at the Gauss points; for F-bar the mean dilatation
    // Jbar = int J dV0 / V0 (de Souza Neto et al. use the centre J; the volume average keeps
    // the patch test on distorted elements, as the uniform-strain B does for `reduced`).
    double Fg[8][9], Cg[8][9], Jg[8];
    double Jbar = 0;
    bool bad = false;
    for (int p = 0; p < 8; ++p) {
      const double* g = &gp_[80 * size_t(e) + 10 * p];  // J0^-1 (9), w det J0
      double Gx[9] = {};
      for (int a = 0; a < 8; ++a)
        for (int i = 0; i < 3; ++i)
          for (int k = 0; k < 3; ++k) Gx[3 * i + k] += ue[a][i] * kGauss.dN[p][a][k];
      t3::mul(Gx, g, Fg[p]);
      Fg[p][0] += 1;
      Fg[p][4] += 1;
      Fg[p][8] += 1;
      t3::cof(Fg[p], Cg[p]);
      Jg[p] = Fg[p][0] * Cg[p][0] + Fg[p][1] * Cg[p][1] + Fg[p][2] * Cg[p][2];
      if (!(Jg[p] > 0.0)) {
        if (r.inverted < 0) r.inverted = e, r.inverted_J = Jg[p];
        bad = true;
        break;
      }
      Jbar += g[9] * Jg[p];
    }
    if (bad) continue;
    Jbar /= V0_[e];
    // Pass 2: stresses. F-bar: Fbar = (Jbar/J)^(1/3) F, A = alpha P(Fbar), s = A:F / 3; the
    // consistent force is int (A - s F^-T) grad N + (S / (Jbar V0)) int J F^-T grad N,
    // S = int s dV0 (the variation of Jbar).
    double Pe[8][9];
    double S = 0;
    if constexpr (kHasSplit<Mat>) {
      // W = W_iso(J^-1/3 F) + U(J): the F-bar scaling leaves the isochoric stress unchanged
      // (alpha P_iso(alpha F) = P_iso(F)), and the consistent force reduces to the classical
      // mean dilatation: P_iso(F) at the points + U'(Jbar) cof F (s = U'(Jbar) Jbar, P_iso:F = 0).
      for (int p = 0; p < 8; ++p) {
        const double w = gp_[80 * size_t(e) + 10 * p + 9];
        const double Jm23 = 1.0 / std::cbrt(Jg[p] * Jg[p]);
        mat.pk1_iso(Fg[p], Cg[p], Jg[p], Jm23, Pe[p]);
        double w_ve = 0;
        if constexpr (kIsViscoelastic<Mat>) {
          double d = 0;
          w_ve = mat.relax(8 * size_t(e) + p, Fg[p], Cg[p], Jg[p], Pe[p], d);
          r.viscoelastic_dissipation += w * d;
        }
        if (!fbar) {
          const double pr = mat.dU(Jg[p]);
          for (int k = 0; k < 9; ++k) Pe[p][k] += pr * Cg[p][k];
        }
        if (energies)
          r.strain_energy += w * (mat.energy_iso(Fg[p], Jm23) + w_ve + (fbar ? 0.0 : mat.U(Jg[p])));
      }
      if (fbar) {
        S = mat.dU(Jbar) * Jbar * V0_[e];
        if (energies) r.strain_energy += V0_[e] * mat.U(Jbar);
      }
    } else {
      for (int p = 0; p < 8; ++p) {
        const double w = gp_[80 * size_t(e) + 10 * p + 9];
        const double* F = Fg[p];
        const double* C = Cg[p];
        const double J = Jg[p];
        if (fbar) {
          // general F-bar: Fbar = (Jbar/J)^(1/3) F, A = alpha P(Fbar), s = A:F / 3
          const double alpha = std::cbrt(Jbar / J);
          double Fb[9], Cb[9], Pb[9];
          for (int k = 0; k < 9; ++k) Fb[k] = alpha * F[k], Cb[k] = alpha * alpha * C[k];
          mat.pk1(Fb, Cb, Jbar, Pb);
          double sp = 0;
          for (int k = 0; k < 9; ++k) sp += alpha * Pb[k] * F[k];
          sp /= 3.0;
          for (int k = 0; k < 9; ++k) Pe[p][k] = alpha * Pb[k] - sp * C[k] / J;
          S += w * sp;
          if (energies) r.strain_energy += w * mat.energy(Fb);
        } else {
          mat.pk1(F, C, J, Pe[p]);
          if (energies) r.strain_energy += w * mat.energy(F);
        }
      }
    }
    const double sJ = fbar ? S / (Jbar * V0_[e]) : 0.0;
    // Pass 3: f_a = sum_p Q_p dN_a/dxi, Q_p = w (P_eff + (q + sJ) cof F) J0^-T
    double fe[8][3] = {};
    for (int p = 0; p < 8; ++p) {
      const double* g = &gp_[80 * size_t(e) + 10 * p];
      double P[9], Q[9];
      for (int k = 0; k < 9; ++k) P[k] = Pe[p][k] + (q + sJ) * Cg[p][k];
      t3::mul_bt(P, g, Q);
      for (int k = 0; k < 9; ++k) Q[k] *= g[9];
      for (int a = 0; a < 8; ++a)
        for (int i = 0; i < 3; ++i)
          fe[a][i] += Q[3 * i] * kGauss.dN[p][a][0] + Q[3 * i + 1] * kGauss.dN[p][a][1] +
                      Q[3 * i + 2] * kGauss.dN[p][a][2];
    }
    for (int a = 0; a < 8; ++a) {
      double* pf = f + 3 * c[a];
      pf[0] -= fe[a][0];
      pf[1] -= fe[a][1];
      pf[2] -= fe[a][2];
    }
  }
  return r;
}

int ElementBlock::state_points() const {
  return params_.formulation == Formulation::Full || params_.formulation == Formulation::Fbar ? 8
                                                                                              : 1;
}

ElementStepResult ElementBlock::internal_forces(const double* u, const double* v, double* f,
                                                bool energies, double dt) {
  if (prony_.n == 0) return internal_forces(u, v, f, energies);
  // the viscoelastic instantiations: the scalar loops with the branches' state
  return std::visit(
      [&](const auto& m) -> ElementStepResult {
        using M = std::decay_t<decltype(m)>;
        if constexpr (!kHasSplit<M>) {
          throw std::logic_error("viscoelasticity needs a hyperelastic material");
        } else {
          const Viscoelastic<M> vm{m, prony_, ve_state_.data(), dt, G0_};
          switch (params_.formulation) {
            case Formulation::Reduced:
              return reduced_forces<kFlanaganBelytschko>(vm, u, v, f, energies);
            case Formulation::AssumedStrain:
              return reduced_forces<kAsqbi>(vm, u, v, f, energies);
            case Formulation::OnePointFbar:
              return reduced_forces<kMeanDilatation>(vm, u, v, f, energies);
            case Formulation::Full:
              return full_forces(vm, u, v, f, energies, false);
            case Formulation::Fbar:
              return full_forces(vm, u, v, f, energies, true);
          }
          return ElementStepResult{};
        }
      },
      material_);
}

ElementStepResult ElementBlock::internal_forces(const double* u, const double* v, double* f,
                                                bool energies) const {
  if (prony_.n > 0)
    throw std::logic_error("a viscoelastic block's forces need the step: internal_forces(..., dt)");
  return std::visit(
      [&](const auto& m) {
        switch (params_.formulation) {
          case Formulation::Reduced:
            if constexpr (kBatchedLoop<std::decay_t<decltype(m)>>)
              if (!scalar_loop_)
                return reduced_forces_batched<kFlanaganBelytschko>(m, u, v, f, energies);
            return reduced_forces<kFlanaganBelytschko>(m, u, v, f, energies);
          case Formulation::AssumedStrain:
            if constexpr (kBatchedLoop<std::decay_t<decltype(m)>>)
              if (!scalar_loop_) return reduced_forces_batched<kAsqbi>(m, u, v, f, energies);
            return reduced_forces<kAsqbi>(m, u, v, f, energies);
          case Formulation::OnePointFbar:
            if constexpr (kBatchedLoop<std::decay_t<decltype(m)>>)
              if (!scalar_loop_)
                return reduced_forces_batched<kMeanDilatation>(m, u, v, f, energies);
            return reduced_forces<kMeanDilatation>(m, u, v, f, energies);
          case Formulation::Full:
            return full_forces(m, u, v, f, energies, false);
          case Formulation::Fbar:
            return full_forces(m, u, v, f, energies, true);
        }
        return ElementStepResult{};
      },
      material_);
}

void ElementBlock::element_fields(const double* u, double* stress6, double* energy_density) const {
  std::visit(
      [&](const auto& mat) {
        for (int e = 0; e < num_elements(); ++e) {
          double ue[8][3];
          gather(conn_[e], u, ue);
          double sig[6] = {}, W = 0;
          auto add_point = [&](const double* F, double w, size_t point) {
            double C[9], P[9], s[9], s6[6];
            t3::cof(F, C);
            const double J = F[0] * C[0] + F[1] * C[1] + F[2] * C[2];
            mat.pk1(F, C, J, P);
            // the geometrically linear model's stress is P = sigma itself
            using M = std::decay_t<decltype(mat)>;
            if constexpr (kHasSplit<M>) {
              if (prony_.n > 0) {
                // the state of the last step: P - sum g P_iso + F S_v, W - sum g W_iso + stored
                const double* st = &ve_state_[point * prony_.stride()];
                const double* Sv = st + 6 * prony_.n + 12;
                const double Jm23 = 1.0 / std::cbrt(J * J), gs = prony_.g_sum();
                const double Sm[9] = {Sv[0], Sv[3], Sv[5], Sv[3], Sv[1],
                                      Sv[4], Sv[5], Sv[4], Sv[2]};
                double Pi[9], FS[9];
                mat.pk1_iso(F, C, J, Jm23, Pi);
                t3::mul(F, Sm, FS);
                for (int k = 0; k < 9; ++k) P[k] += FS[k] - gs * Pi[k];
                double stored = 0;
                for (int i = 0; i < prony_.n; ++i)
                  if (prony_.g[i] > 0)
                    stored += ve::ddot6(st + 6 * i, st + 6 * i) / (4 * prony_.g[i] * G0_);
                W += w * (stored - gs * mat.energy_iso(F, Jm23));
              }
            }
            if constexpr (std::is_same_v<M, LinearElastic>) {
              t3::sym6(P, s6);
              for (int k = 0; k < 6; ++k) sig[k] += w * s6[k];
            } else {
              t3::mul_bt(P, F, s);  // J sigma = P F^T
              t3::sym6(s, s6);
              for (int k = 0; k < 6; ++k) sig[k] += w * s6[k] / J;
            }
            W += w * mat.energy(F);
          };
          if (params_.formulation == Formulation::Reduced ||
              params_.formulation == Formulation::AssumedStrain ||
              params_.formulation == Formulation::OnePointFbar) {
            double B[24];
            unbatch(B0_, e, 24, B);
            double F[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
            for (int a = 0; a < 8; ++a)
              for (int i = 0; i < 3; ++i)
                for (int j = 0; j < 3; ++j) F[3 * i + j] += ue[a][i] * B[3 * a + j];
            add_point(F, 1.0, size_t(e));
          } else {
            double Fg[8][9], Jbar = 0;
            for (int p = 0; p < 8; ++p) {
              const double* g = &gp_[80 * size_t(e) + 10 * p];
              double Gx[9] = {};
              for (int a = 0; a < 8; ++a)
                for (int i = 0; i < 3; ++i)
                  for (int k = 0; k < 3; ++k) Gx[3 * i + k] += ue[a][i] * kGauss.dN[p][a][k];
              t3::mul(Gx, g, Fg[p]);
              Fg[p][0] += 1, Fg[p][4] += 1, Fg[p][8] += 1;
              Jbar += g[9] * t3::det(Fg[p]) / V0_[e];
            }
            for (int p = 0; p < 8; ++p) {
              double* F = Fg[p];
              if (params_.formulation == Formulation::Fbar) {
                const double alpha = std::cbrt(Jbar / t3::det(F));
                for (int k = 0; k < 9; ++k) F[k] *= alpha;
              }
              add_point(F, gp_[80 * size_t(e) + 10 * p + 9] / V0_[e], 8 * size_t(e) + p);
            }
          }
          for (int k = 0; k < 6; ++k) stress6[6 * size_t(e) + k] = sig[k];
          energy_density[e] = W;
        }
      },
      material_);
}

std::vector<double> ElementBlock::reference_stable_steps() const {
  std::vector<double> dt(num_elements());
  std::visit(
      [&](const auto& mat) {
        const double I[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
        double Kt, Gt;
        mat.wave_moduli(I, 1.0, Kt, Gt);
        for (int e = 0; e < num_elements(); ++e) {
          const double cd = std::sqrt((Kt + 4.0 / 3.0 * Gt) / rho_[e]);
          double Mc[9];
          if (Mc_.empty()) {  // the one-point formulations: from X, as their loops
            double X[8][3], Jc[9];
            gather(conn_[e], X0_.data(), X);
            centre_jacobian(X, Jc);
            centre_inverse_transpose(Jc, Mc);
          } else {
            unbatch(Mc_, e, 9, Mc);
          }
          dt[e] =
              element_dt(char_length(I, 1.0, Mc), cd, 0.0, params_.bv_linear, params_.bv_quadratic);
        }
      },
      material_);
  return dt;
}

void ElementBlock::centre(int e, const double* x0, const double* u, double x[3], double* J) const {
  double Jx[9] = {}, JX[9] = {};
  x[0] = x[1] = x[2] = 0;
  for (int a = 0; a < 8; ++a)
    for (int i = 0; i < 3; ++i) {
      const size_t k = 3 * size_t(conn_[e][a]) + i;
      x[i] += (x0[k] + u[k]) / 8;
      for (int j = 0; j < 3; ++j)
        JX[3 * i + j] += x0[k] * kXi[a][j] / 8, Jx[3 * i + j] += (x0[k] + u[k]) * kXi[a][j] / 8;
    }
  *J = t3::det(Jx) / t3::det(JX);
}

double ElementBlock::wave_modulus() const {
  return std::visit(
      [](const auto& mat) {
        const double I[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
        double Kt, Gt;
        mat.wave_moduli(I, 1.0, Kt, Gt);
        return Kt + 4.0 / 3.0 * Gt;
      },
      material_);
}

double ElementBlock::scale_density(const std::vector<double>& factor) {
  double added = 0;
  for (int e = 0; e < num_elements(); ++e) {
    added += (factor[e] - 1.0) * rho_[e] * V0_[e];
    rho_[e] *= factor[e];
  }
  return added;
}

}  // namespace grip
