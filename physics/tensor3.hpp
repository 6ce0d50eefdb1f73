#pragma once
// 3x3 tensors as plain double[9], row-major (A[3*i + j] = A_ij): inlined value helpers for the
// element kernels (no allocation, no virtual calls).
#include <cmath>

namespace grip::t3 {

inline double det(const double* A) {
  return A[0] * (A[4] * A[8] - A[5] * A[7]) - A[1] * (A[3] * A[8] - A[5] * A[6]) +
         A[2] * (A[3] * A[7] - A[4] * A[6]);
}

/// Cofactor matrix: cof(A) = det(A) A^-T.
inline void cof(const double* A, double* C) {
  C[0] = A[4] * A[8] - A[5] * A[7];
  C[1] = A[5] * A[6] - A[3] * A[8];
  C[2] = A[3] * A[7] - A[4] * A[6];
  C[3] = A[2] * A[7] - A[1] * A[8];
  C[4] = A[0] * A[8] - A[2] * A[6];
  C[5] = A[1] * A[6] - A[0] * A[7];
  C[6] = A[1] * A[5] - A[2] * A[4];
  C[7] = A[2] * A[3] - A[0] * A[5];
  C[8] = A[0] * A[4] - A[1] * A[3];
}

/// C = A B
inline void mul(const double* A, const double* B, double* C) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      C[3 * i + j] = A[3 * i] * B[j] + A[3 * i + 1] * B[3 + j] + A[3 * i + 2] * B[6 + j];
}

/// C = A B^T
inline void mul_bt(const double* A, const double* B, double* C) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      C[3 * i + j] =
          A[3 * i] * B[3 * j] + A[3 * i + 1] * B[3 * j + 1] + A[3 * i + 2] * B[3 * j + 2];
}

inline double ddot(const double* A, const double* B) {
  double s = 0;
  for (int k = 0; k < 9; ++k) s += A[k] * B[k];
  return s;
}

inline double trace(const double* A) {
  return A[0] + A[4] + A[8];
}

/// Rotation R of the polar decomposition A = R U (det A > 0): Newton's iteration
/// R <- (z R + R^-T / z) / 2 with the determinant scaling z = |det R|^(-1/3) (Higham 1986) on the
/// first two iterations, until an update changes R by less than 1e-8 (Frobenius norm): the
/// iteration converges quadratically (sigma - 1 -> (sigma - 1)^2 / (2 sigma) for each singular
/// value), so the result of that update is within 1e-16 of orthogonal: rounding. A rotation is
/// returned after one iteration. No allocation.
inline void polar_rotation(const double* A, double* R) {
  double C[9];
  for (int k = 0; k < 9; ++k) R[k] = A[k];
  for (int it = 0; it < 30; ++it) {
    cof(R, C);
    const double d = R[0] * C[0] + R[1] * C[1] + R[2] * C[2];
    const double z = it < 2 ? 1.0 / std::cbrt(std::abs(d)) : 1.0;
    const double izd = 1.0 / (z * d);  // R^-T = cof(R) / det R
    double change = 0;
    for (int k = 0; k < 9; ++k) {
      const double r = 0.5 * (z * R[k] + C[k] * izd);
      change += (r - R[k]) * (r - R[k]);
      R[k] = r;
    }
    if (change < 1e-16) break;
  }
}

/// Symmetric part in Voigt-like order xx yy zz xy yz xz (the order of the stress output).
inline void sym6(const double* A, double* s) {
  s[0] = A[0];
  s[1] = A[4];
  s[2] = A[8];
  s[3] = 0.5 * (A[1] + A[3]);
  s[4] = 0.5 * (A[5] + A[7]);
  s[5] = 0.5 * (A[2] + A[6]);
}

}  // namespace grip::t3
