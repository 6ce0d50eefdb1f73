#pragma once
// The largest eigenvalue omega_max^2 of M^-1 K of an element block, by power iteration with the
// Rayleigh quotient (shared by the stable-step tests). The operator is the block's own internal
// force applied to displacements of size eps (linear there: no element comes near J <= 0);
// `fixed` zeroes constrained components; the start vector is a fixed LCG sequence, so the result
// is reproducible. With tol > 0 the iteration stops when omega^2 changes by less than tol over
// `every` iterations.
#include <algorithm>
#include <cmath>
#include <vector>

#include "physics/element_block.hpp"

namespace grip::test {

struct PowerIteration {
  double lambda = 0;  ///< omega_max^2, 1/s^2
  int iterations = 0;
  double change = 1;  ///< relative change of lambda over the last `every` iterations
};

inline PowerIteration omega_max_squared(const ElementBlock& block, const std::vector<double>& mass,
                                        const std::vector<char>& fixed, double eps, int max_iter,
                                        double tol = 0.0, int every = 500) {
  const size_t m = fixed.size();
  std::vector<double> u(m), v(m, 0.0), f(m);
  unsigned seed = 12345;
  for (double& x : u) {
    seed = seed * 1664525u + 1013904223u;
    x = (seed >> 8) / double(1u << 24) - 0.5;
  }
  PowerIteration r;
  double lam_checkpoint = 0;
  int it = 0;
  for (; it < max_iter; ++it) {
    double nrm = 0;
    for (size_t i = 0; i < m; ++i) {
      if (fixed[i]) u[i] = 0;
      nrm += mass[i / 3] * u[i] * u[i];
    }
    nrm = std::sqrt(nrm);
    for (double& x : u) x *= eps / nrm;
    std::fill(f.begin(), f.end(), 0.0);
    block.internal_forces(u.data(), v.data(), f.data(), false);  // f = -K u
    double q = 0;
    for (size_t i = 0; i < m; ++i) {
      const double w = fixed[i] ? 0.0 : -f[i] / mass[i / 3];  // M^-1 K u
      q += mass[i / 3] * u[i] * w;
      u[i] = w;
    }
    r.lambda = q / (eps * eps);  // Rayleigh quotient u^T K u / u^T M u (M-normalised u)
    if (tol > 0 && it % every == every - 1) {
      r.change = std::abs(r.lambda - lam_checkpoint) / r.lambda;
      if (r.change < tol) break;
      lam_checkpoint = r.lambda;
    }
  }
  r.iterations = std::min(it + 1, max_iter);
  return r;
}

}  // namespace grip::test
