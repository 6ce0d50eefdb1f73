#pragma once
// Rigid analytical master surfaces with a prescribed rigid motion:
//   plane    (point p, unit normal n): gap g = (x - p(t)) . n, the body on the side n points to
//   cylinder (axis point c, unit axis a, radius R; contact on the outside): with
//            r = (x - c(t)) - ((x - c(t)) . a) a, g = |r| - R, n = r / |r|
// p(t) = p0 + V int_0^t amp, and the cylinder spins at omega amp(t) about its axis, so the
// surface velocity at the contact point is V amp + omega amp a x (x_c - c).
#include <cmath>

#include "common/amplitude.hpp"

namespace grip {

struct RigidSurface {
  enum class Type { Plane, Cylinder };
  Type type = Type::Plane;
  double point[3] = {0, 0, 0};
  double normal[3] = {0, 0, 1};  ///< plane, unit
  double axis[3] = {0, 1, 0};    ///< cylinder, unit
  double radius = 0;
  double velocity[3] = {0, 0, 0};
  double omega = 0;
  Amplitude amp;

  /// Gap, outward unit normal and surface velocity at the closest point to x at time t.
  /// Returns false where the normal is undefined (a node on the cylinder's axis).
  bool project(const double* x, double t, double& g, double* n, double* vm) const {
    const double s = amp.integral(t), a = amp(t);
    const double c[3] = {point[0] + velocity[0] * s, point[1] + velocity[1] * s,
                         point[2] + velocity[2] * s};
    const double d[3] = {x[0] - c[0], x[1] - c[1], x[2] - c[2]};
    if (type == Type::Plane) {
      g = d[0] * normal[0] + d[1] * normal[1] + d[2] * normal[2];
      for (int k = 0; k < 3; ++k) n[k] = normal[k], vm[k] = velocity[k] * a;
      return true;
    }
    const double da = d[0] * axis[0] + d[1] * axis[1] + d[2] * axis[2];
    const double r[3] = {d[0] - da * axis[0], d[1] - da * axis[1], d[2] - da * axis[2]};
    const double rn = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
    if (!(rn > 1e-12 * radius)) return false;
    g = rn - radius;
    for (int k = 0; k < 3; ++k) n[k] = r[k] / rn;
    // contact point relative to the axis: R n (plus the axial offset, which a x removes)
    const double w = omega * a * radius;
    const double axn[3] = {axis[1] * n[2] - axis[2] * n[1], axis[2] * n[0] - axis[0] * n[2],
                           axis[0] * n[1] - axis[1] * n[0]};
    for (int k = 0; k < 3; ++k) vm[k] = velocity[k] * a + w * axn[k];
    return true;
  }
};

}  // namespace grip
