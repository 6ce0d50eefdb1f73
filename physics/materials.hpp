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
    const double I1 = t3::ddot(F, F), a = 2 * C10 / 3 * Jm23 / J;
    for (int k = 0; k < 9; ++k) dG[k] = a * (2 * F[k] - 5.0 / 3.0 * I1 * C[k] / J);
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
    const double a = 2 * C10 / 3 * Jm23 / J, d = 2 * C01 / 3 * Jm23 * Jm23 / J;
    const double G = a * I1 + d * I2;
    // d(J^-n) = -n J^-n F^-T, F^-T = C / J: the J terms give -(5/3 a I1 + 7/3 d I2) C / J
    const double cj = -(5.0 / 3.0 * a * I1 + 7.0 / 3.0 * d * I2) / J;
    for (int k = 0; k < 9; ++k) dG[k] = 2 * a * F[k] + 2 * d * (I1 * F[k] - bF[k]) + cj * C[k];
    return G;
  }
};

/// Materials with the isochoric/volumetric split (pk1_iso, dU, U, energy_iso).
template <class M>
constexpr bool kHasSplit = !std::is_same_v<M, LinearElastic>;

using Material = std::variant<LinearElastic, NeoHookean, MooneyRivlin>;

}  // namespace grip
