#pragma once
// Amplitudes: a time history a(t) multiplying a prescribed value. smooth_step is Abaqus'
// 10s^3 - 15s^4 + 6s^5 (zero first and second derivative at both ends); sine is
// sin(2 pi frequency (t - start)) from `start` on (0 before; `end` unused).
#include <cmath>

namespace grip {

struct Amplitude {
  enum class Type { Constant, Ramp, SmoothStep, Sine };
  Type type = Type::Constant;
  double start = 0.0, end = 0.0, frequency = 0.0;

  double operator()(double t) const {
    if (type == Type::Constant) return 1.0;
    if (t <= start) return 0.0;
    if (type == Type::Sine) return std::sin(2 * M_PI * frequency * (t - start));
    if (t >= end) return 1.0;
    const double s = (t - start) / (end - start);
    if (type == Type::Ramp) return s;
    return s * s * s * (10.0 + s * (-15.0 + 6.0 * s));
  }

  /// Integral of a from 0 to t (the displacement of a motion whose velocity follows a).
  double integral(double t) const {
    if (type == Type::Constant) return t;
    if (t <= start) return 0.0;
    if (type == Type::Sine) {
      const double w = 2 * M_PI * frequency;
      return (1.0 - std::cos(w * (t - start))) / w;
    }
    const double T = end - start;
    if (t >= end) return 0.5 * T + (t - end);
    const double s = (t - start) / T;
    if (type == Type::Ramp) return 0.5 * T * s * s;
    return T * s * s * s * s * (2.5 + s * (-3.0 + s));
  }
};

}  // namespace grip
