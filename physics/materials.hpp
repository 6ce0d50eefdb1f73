#pragma once
// Materials: validated parameters plus pure functions of the deformation gradient F.
//   pk1(F, C, J, P)  first Piola-Kirchhoff stress P = dW/dF, given C = cof(F) and J = det F
//                    (the kernel has them already)
//   energy(F)        strain energy per reference volume W
//   wave_moduli(F)   tangent bulk and shear moduli (K_t, G_t) for the dilatational wave speed
//                    c_d = sqrt((K_t + 4/3 G_t) / rho) of the stable step
//   shear_modulus()  small-strain shear modulus (hourglass stiffness, penalty estimates)
//   shear_tangent(F, C, J, Jm23, dG)  current shear modulus G_t (as in wave_moduli) and its
//                    gradient dG_t/dF (the assumed-strain stabilisation's energy G_t E(q))
// Holzapfel, Nonlinear Solid Mechanics (2000), sections 6.4-6.5 for the isochoric split.
#include <algorithm>
#include <cmath>
#include <type_traits>
#include <variant>

#include "physics/tensor3.hpp"

namespace grip {

/// Geometrically linear isotropic elasticity, for verification: eps = sym(F - I),
/// P = sigma = lambda tr(eps) I + 2 mu eps, W = eps : C : eps / 2.
struct LinearElastic {
  double E, nu;
  double lambda() const { return E * nu / ((1 + nu) * (1 - 2 * nu)); }
  double mu() const { return E / (2 * (1 + nu)); }
  double shear_modulus() const { return mu(); }

  void pk1(const double* F, const double*, double, double* P) const {
    const double l = lambda(), m = mu();
    const double tr = F[0] + F[4] + F[8] - 3.0;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        const double eps = 0.5 * (F[3 * i + j] + F[3 * j + i]) - (i == j ? 1.0 : 0.0);
        P[3 * i + j] = 2 * m * eps + (i == j ? l * tr : 0.0);
      }
  }
  double energy(const double* F) const {
    double P[9], eps[9];
    pk1(F, nullptr, 0.0, P);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        eps[3 * i + j] = 0.5 * (F[3 * i + j] + F[3 * j + i]) - (i == j ? 1.0 : 0.0);
    return 0.5 * t3::ddot(P, eps);
  }
  void wave_moduli(const double*, double, double& K_t, double& G_t) const {
    K_t = lambda() + 2.0 / 3.0 * mu();
    G_t = mu();
  }
  void wave_moduli(const double* F, double J, double, double& K_t, double& G_t) const {
    wave_moduli(F, J, K_t, G_t);
  }
  double shear_tangent(const double*, const double*, double, double, double* dG) const {
    for (int k = 0; k < 9; ++k) dG[k] = 0.0;
    return mu();
  }
};

/// Compressible neo-Hookean: W = C10 (J^-2/3 I1 - 3) + K/2 (J - 1)^2, with
/// P = 2 C10 J^-2/3 (F - I1/3 F^-T) + K J (J - 1) F^-T.
/// The isochoric/volumetric split W = W_iso(J^-1/3 F) + U(J) is exposed (pk1_iso, dU): with it
/// the F-bar element needs no per-point cube root of Jbar/J (docs/theory.md section 3).
struct NeoHookean {
  double C10, K;
  double shear_modulus() const { return 2 * C10; }

  /// P_iso = 2 C10 J^-2/3 (F - I1/3 F^-T), Jm23 = J^-2/3 (the kernel has it)
  void pk1_iso(const double* F, const double* C, double J, double Jm23, double* P) const {
    const double a = 2 * C10 * Jm23;
    const double c = -a * t3::ddot(F, F) / (3 * J);  // F^-T = C / J
    for (int k = 0; k < 9; ++k) P[k] = a * F[k] + c * C[k];
  }
  double dU(double J) const { return K * (J - 1); }  ///< U'(J), U = K/2 (J - 1)^2
  double U(double J) const { return 0.5 * K * (J - 1) * (J - 1); }
  double energy_iso(const double* F, double Jm23) const {
    return C10 * (t3::ddot(F, F) * Jm23 - 3.0);
  }

  void pk1(const double* F, const double* C, double J, double* P) const {
    pk1_iso(F, C, J, 1.0 / std::cbrt(J * J), P);
    const double p = dU(J);  // J U' F^-T = U' cof F
    for (int k = 0; k < 9; ++k) P[k] += p * C[k];
  }
  double energy(const double* F) const {
    const double J = t3::det(F);
    return energy_iso(F, 1.0 / std::cbrt(J * J)) + U(J);
  }
  /// K_t = J dp/dJ with p = K (J - 1) is K J; bounded below by K so that compression never
  /// lowers the estimate. G_t: current shear stiffness mu J^-5/3 I1/3 (= mu at F = I).
  void wave_moduli(const double* F, double J, double Jm23, double& K_t, double& G_t) const {
    K_t = K * std::max(1.0, J);
    G_t = 2 * C10 * t3::ddot(F, F) * Jm23 / (3.0 * J);
  }
  void wave_moduli(const double* F, double J, double& K_t, double& G_t) const {
    wave_moduli(F, J, 1.0 / std::cbrt(J * J), K_t, G_t);
  }
  /// G_t = (2 C10 / 3) I1 J^-5/3; dG_t/dF = (2 C10 / 3) J^-5/3 (2 F - 5/3 I1 F^-T)
  double shear_tangent(const double* F, const double* C, double J, double Jm23, double* dG) const {
    const double I1 = t3::ddot(F, F), a = 2.0 / 3.0 * C10 * Jm23 / J;
    const double c = 5.0 / 3.0 * I1 / J;  // one division, not one per component
    for (int k = 0; k < 9; ++k) dG[k] = a * (2 * F[k] - c * C[k]);
    return a * I1;
  }
};

/// Compressible Mooney-Rivlin: W = C10 (I1bar - 3) + C01 (I2bar - 3) + K/2 (J - 1)^2.
/// P = 2 C10 J^-2/3 (F - I1/3 F^-T) + 2 C01 J^-4/3 (I1 F - b F - 2/3 I2 F^-T) + K J (J-1) F^-T.
struct MooneyRivlin {
  double C10, C01, K;
  double shear_modulus() const { return 2 * (C10 + C01); }

  void pk1_iso(const double* F, const double* C, double J, double Jm23, double* P) const {
    double b[9], bF[9];
    t3::mul_bt(F, F, b);
    t3::mul(b, F, bF);
    const double I1 = t3::trace(b);
    const double I2 = 0.5 * (I1 * I1 - t3::ddot(b, b));
    const double a = 2 * C10 * Jm23, d = 2 * C01 * Jm23 * Jm23;
    const double c = (-a * I1 / 3 - d * 2.0 / 3.0 * I2) / J;
    for (int k = 0; k < 9; ++k) P[k] = (a + d * I1) * F[k] - d * bF[k] + c * C[k];
  }
  double dU(double J) const { return K * (J - 1); }
  double U(double J) const { return 0.5 * K * (J - 1) * (J - 1); }
  double energy_iso(const double* F, double Jm23) const {
    double b[9];
    t3::mul_bt(F, F, b);
    const double I1 = t3::trace(b);
    const double I2 = 0.5 * (I1 * I1 - t3::ddot(b, b));
    return C10 * (I1 * Jm23 - 3) + C01 * (I2 * Jm23 * Jm23 - 3);
  }

  void pk1(const double* F, const double* C, double J, double* P) const {
    pk1_iso(F, C, J, 1.0 / std::cbrt(J * J), P);
    const double p = dU(J);
    for (int k = 0; k < 9; ++k) P[k] += p * C[k];
  }
  double energy(const double* F) const {
    const double J = t3::det(F);
    return energy_iso(F, 1.0 / std::cbrt(J * J)) + U(J);
  }
  void wave_moduli(const double* F, double J, double Jm23, double& K_t, double& G_t) const {
    double b[9];
    t3::mul_bt(F, F, b);
    const double I1 = t3::trace(b);
    const double I2 = 0.5 * (I1 * I1 - t3::ddot(b, b));
    K_t = K * std::max(1.0, J);
    G_t = (2 * C10 * I1 / 3.0 * Jm23 + 2 * C01 * I2 / 3.0 * Jm23 * Jm23) / J;
  }
  void wave_moduli(const double* F, double J, double& K_t, double& G_t) const {
    wave_moduli(F, J, 1.0 / std::cbrt(J * J), K_t, G_t);
  }
  /// G_t = (2/3)(C10 I1 J^-5/3 + C01 I2 J^-7/3), dI1/dF = 2 F, dI2/dF = 2 (I1 F - b F)
  double shear_tangent(const double* F, const double* C, double J, double Jm23, double* dG) const {
    double b[9], bF[9];
    t3::mul_bt(F, F, b);
    t3::mul(b, F, bF);
    const double I1 = t3::trace(b);
    const double I2 = 0.5 * (I1 * I1 - t3::ddot(b, b));
    const double iJ = 1.0 / J;
    const double a = 2.0 / 3.0 * C10 * Jm23 * iJ, d = 2.0 / 3.0 * C01 * Jm23 * Jm23 * iJ;
    const double G = a * I1 + d * I2;
    // d(J^-n) = -n J^-n F^-T, F^-T = C / J: the J terms give -(5/3 a I1 + 7/3 d I2) C / J
    const double cj = -(5.0 / 3.0 * a * I1 + 7.0 / 3.0 * d * I2) * iJ;
    for (int k = 0; k < 9; ++k) dG[k] = 2 * a * F[k] + 2 * d * (I1 * F[k] - bF[k]) + cj * C[k];
    return G;
  }
};

/// Materials with the isochoric/volumetric split (pk1_iso, dU, U, energy_iso).
template <class M>
constexpr bool kHasSplit = !std::is_same_v<M, LinearElastic>;

using Material = std::variant<LinearElastic, NeoHookean, MooneyRivlin>;

/// Prony series of the isochoric stress (Abaqus' *VISCOELASTIC, TIME=PRONY): relative shear
/// moduli g_i >= 0 (sum < 1) and relaxation times tau_i > 0. The material's moduli are the
/// instantaneous ones; the relaxation modulus is G(t) = G0 (1 - sum g_i (1 - exp(-t/tau_i))).
/// n = 0: elastic. Fixed size (no allocation), at most kMaxTerms terms.
struct Prony {
  static constexpr int kMaxTerms = 8;
  int n = 0;
  double g[kMaxTerms] = {}, tau[kMaxTerms] = {};
  double g_sum() const {
    double s = 0;
    for (int i = 0; i < n; ++i) s += g[i];
    return s;
  }
  /// doubles of state per integration point: Q_i (6 each), S_iso, C and S_v of the last update
  int stride() const { return 6 * n + 18; }
};

namespace ve {
// symmetric tensors as 6 components xx yy zz xy yz xz
inline double ddot6(const double* A, const double* B) {
  return A[0] * B[0] + A[1] * B[1] + A[2] * B[2] + 2 * (A[3] * B[3] + A[4] * B[4] + A[5] * B[5]);
}
}  // namespace ve

/// The viscoelastic form of a hyperelastic material Base (docs/theory.md section 2b): the
/// isochoric second Piola-Kirchhoff stress S_iso = F^-1 P_iso relaxes through Maxwell branches
///   Q_i(n+1) = exp(-x_i) Q_i(n) + g_i (1 - exp(-x_i)) / x_i (S_iso(n+1) - S_iso(n)), x_i =
///   dt/tau_i
/// (exact for S_iso linear in time over the step), and the stress is
///   S = (1 - sum g_i) S_iso + DEV(sum Q_i) + S_vol,  DEV(A) = A - (A:C) C^-1 / 3,
/// referential, hence objective; DEV keeps the Kirchhoff overstress traceless (the volumetric
/// response stays elastic). The stable step and the stabilisation use the instantaneous moduli
/// of Base (wave_moduli, shear_tangent forward to it). energy_iso is the long-term (equilibrium)
/// part (1 - sum g_i) W_iso; relax() returns what the branches store.
/// state: [point][Prony::stride()], advanced by relax() over the step dt.
template <class Base>
struct Viscoelastic {
  const Base& base;
  const Prony& prony;
  double* state;
  double dt;
  double G0;  ///< instantaneous small-strain shear modulus (the branches' stored energy)

  double shear_modulus() const { return base.shear_modulus(); }
  void pk1_iso(const double* F, const double* C, double J, double Jm23, double* P) const {
    base.pk1_iso(F, C, J, Jm23, P);
  }
  double dU(double J) const { return base.dU(J); }
  double U(double J) const { return base.U(J); }
  double energy_iso(const double* F, double Jm23) const {
    return (1.0 - prony.g_sum()) * base.energy_iso(F, Jm23);
  }
  void wave_moduli(const double* F, double J, double Jm23, double& K_t, double& G_t) const {
    base.wave_moduli(F, J, Jm23, K_t, G_t);
  }
  void wave_moduli(const double* F, double J, double& K_t, double& G_t) const {
    base.wave_moduli(F, J, K_t, G_t);
  }
  double shear_tangent(const double* F, const double* C, double J, double Jm23, double* dG) const {
    return base.shear_tangent(F, C, J, Jm23, dG);
  }

  /// Advances the branches of integration point `point` to F and turns P (in: the instantaneous
  /// P_iso(F), out: (1 - sum g_i) P_iso + F DEV(sum Q_i)). C = cof F, J = det F. Adds to
  /// `dissipated` the energy per reference volume dissipated over the step: the work of the
  /// overstress (trapezoidal in the Green-Lagrange strain) minus the change of the stored
  /// energy sum |Q_i|^2 / (4 g_i G0). Returns the stored energy per reference volume.
  double relax(size_t point, const double* F, const double* C, double J, double* P,
               double& dissipated) const {
    const int n = prony.n;
    double* s = state + point * size_t(prony.stride());
    double* Q = s;
    double* S_prev = s + 6 * n;
    double* C_prev = s + 6 * n + 6;
    double* Sv_prev = s + 6 * n + 12;
    // S_iso = F^-1 P_iso, F^-1 = cof(F)^T / J; C = F^T F; C^-1 = F^-1 F^-T
    double Fi[9], Sf[9];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) Fi[3 * i + j] = C[3 * j + i] / J;
    t3::mul(Fi, P, Sf);
    const double S[6] = {
        Sf[0], Sf[4], Sf[8], 0.5 * (Sf[1] + Sf[3]), 0.5 * (Sf[5] + Sf[7]), 0.5 * (Sf[2] + Sf[6])};
    double Cr[9], Ci[9];
    t3::mul_bt(Fi, Fi, Ci);  // F^-1 F^-T
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        Cr[3 * i + j] = F[i] * F[j] + F[3 + i] * F[3 + j] + F[6 + i] * F[6 + j];
    const double C6[6] = {Cr[0], Cr[4], Cr[8], Cr[1], Cr[5], Cr[2]};
    const double Ci6[6] = {Ci[0], Ci[4], Ci[8], Ci[1], Ci[5], Ci[2]};
    double stored_old = 0, stored = 0, Qs[6] = {};
    for (int i = 0; i < n; ++i) {
      double* q = Q + 6 * i;
      const double x = dt / prony.tau[i];
      const double a = std::exp(-x);
      const double b = x > 1e-8 ? -std::expm1(-x) / x : 1.0 - 0.5 * x;
      const double w = prony.g[i] > 0 ? 1.0 / (4.0 * prony.g[i] * G0) : 0.0;  // g = 0: Q = 0
      stored_old += w * ve::ddot6(q, q);
      for (int k = 0; k < 6; ++k) {
        q[k] = a * q[k] + prony.g[i] * b * (S[k] - S_prev[k]);
        Qs[k] += q[k];
      }
      stored += w * ve::ddot6(q, q);
    }
    const double tr = ve::ddot6(Qs, C6) / 3.0;
    double Sv[6], work = 0;
    for (int k = 0; k < 6; ++k) Sv[k] = Qs[k] - tr * Ci6[k];
    // dE = (C - C_prev) / 2 (the shear components of the 6-vectors are the tensor's)
    for (int k = 0; k < 6; ++k) {
      const double dE = 0.5 * (C6[k] - C_prev[k]);
      work += 0.5 * (Sv[k] + Sv_prev[k]) * dE * (k < 3 ? 1.0 : 2.0);
    }
    dissipated += work - (stored - stored_old);
    for (int k = 0; k < 6; ++k) S_prev[k] = S[k], C_prev[k] = C6[k], Sv_prev[k] = Sv[k];
    // P = (1 - sum g) P_iso + F Sv
    const double c = 1.0 - prony.g_sum();
    const double Sm[9] = {Sv[0], Sv[3], Sv[5], Sv[3], Sv[1], Sv[4], Sv[5], Sv[4], Sv[2]};
    double FS[9];
    t3::mul(F, Sm, FS);
    for (int k = 0; k < 9; ++k) P[k] = c * P[k] + FS[k];
    return stored;
  }
  /// The state of a point at rest: no branch stress, C = I.
  static void initial_state(const Prony& p, double* s) {
    for (int k = 0; k < p.stride(); ++k) s[k] = 0.0;
    double* C = s + 6 * p.n + 6;
    C[0] = C[1] = C[2] = 1.0;
  }
};

template <class M>
constexpr bool kIsViscoelastic = false;
template <class B>
constexpr bool kIsViscoelastic<Viscoelastic<B>> = true;

}  // namespace grip
