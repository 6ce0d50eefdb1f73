#pragma once
// Rigid analytical master surfaces with a prescribed rigid motion:
//   plane    (point p, unit normal n): gap g = (x - p(t)) . n, the body on the side n points to
//   cylinder (axis point c, unit axis a, radius R; contact on the outside): with
//            r = (x - c(t)) - ((x - c(t)) . a) a, g = |r| - R, n = r / |r|
// p(t) = p0 + V int_0^t amp, and the cylinder spins at omega amp(t) about its axis, so the
// surface velocity at the contact point is V amp + omega amp a x (x_c - c).
// A plane's velocity may be turned about its normal by a slip angle beta(t) = slip_angle
// slip_amp(t) (a road under a cornering tire, Flat-Trac style): v = R_n(beta) V amp. The turn
// keeps the normal component of V, so the gap is the same as without it; only the in-plane
// direction of the road's motion, hence the slip, changes.
// The motion is evaluated once per step (`at`), the projection per node (`project`).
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
  double slip_angle = 0;  ///< plane: turn of the velocity about the normal, rad, times slip_amp
  Amplitude slip_amp;

  /// The surface's motion at one time: its reference point, translational velocity, spin rate.
  struct Motion {
    double c[3];
    double v[3];
    double w;
  };

  /// The motion at time t (amplitudes and the turn evaluated here, once per step).
  Motion at(double t) const {
    Motion m;
    const double s = amp.integral(t), a = amp(t);
    for (int k = 0; k < 3; ++k) m.c[k] = point[k] + velocity[k] * s, m.v[k] = velocity[k] * a;
    m.w = omega * a;
    if (type == Type::Plane && slip_angle != 0.0) {
      // Rodrigues: v' = v cos b + (n x v) sin b + n (n . v)(1 - cos b)
      const double b = slip_angle * slip_amp(t), cb = std::cos(b), sb = std::sin(b);
      const double* n = normal;
      const double nv = n[0] * m.v[0] + n[1] * m.v[1] + n[2] * m.v[2];
      const double nxv[3] = {n[1] * m.v[2] - n[2] * m.v[1], n[2] * m.v[0] - n[0] * m.v[2],
                             n[0] * m.v[1] - n[1] * m.v[0]};
      for (int k = 0; k < 3; ++k) m.v[k] = m.v[k] * cb + nxv[k] * sb + n[k] * nv * (1.0 - cb);
    }
    return m;
  }

  /// Gap, outward unit normal and surface velocity at the closest point to x for the motion m.
  /// Returns false where the normal is undefined (a node on the cylinder's axis).
  bool project(const double* x, const Motion& m, double& g, double* n, double* vm) const {
    const double d[3] = {x[0] - m.c[0], x[1] - m.c[1], x[2] - m.c[2]};
    if (type == Type::Plane) {
      g = d[0] * normal[0] + d[1] * normal[1] + d[2] * normal[2];
      for (int k = 0; k < 3; ++k) n[k] = normal[k], vm[k] = m.v[k];
      return true;
    }
    const double da = d[0] * axis[0] + d[1] * axis[1] + d[2] * axis[2];
    const double r[3] = {d[0] - da * axis[0], d[1] - da * axis[1], d[2] - da * axis[2]};
    const double rn = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
    if (!(rn > 1e-12 * radius)) return false;
    g = rn - radius;
    for (int k = 0; k < 3; ++k) n[k] = r[k] / rn;
    // contact point relative to the axis: R n (plus the axial offset, which a x removes)
    const double w = m.w * radius;
    const double axn[3] = {axis[1] * n[2] - axis[2] * n[1], axis[2] * n[0] - axis[0] * n[2],
                           axis[0] * n[1] - axis[1] * n[0]};
    for (int k = 0; k < 3; ++k) vm[k] = m.v[k] + w * axn[k];
    return true;
  }
};

}  // namespace grip
