#pragma once
// Amplitudes: a time history a(t) multiplying a prescribed value. smooth_step is Abaqus'
// 10s^3 - 15s^4 + 6s^5 (zero first and second derivative at both ends); sine is
// sin(2 pi frequency (t - start)) from `start` on (0 before; `end` unused); table is piecewise
// linear through (times[i], values[i]), held at the first value before the first time and at
// the last after the last (as Abaqus' tabular amplitude). A table is evaluated once per step per
// object that uses it (a binary search over its points), never per node.
#include <algorithm>
#include <cmath>
#include <vector>

namespace grip {

struct Amplitude {
  enum class Type { Constant, Ramp, SmoothStep, Sine, Table };
  Type type = Type::Constant;
  double start = 0.0, end = 0.0, frequency = 0.0;
  std::vector<double> times, values;  ///< table: increasing times, values at them

  double operator()(double t) const {
    if (type == Type::Constant) return 1.0;
    if (type == Type::Table) {
      const size_t k = segment(t);
      if (t <= times.front()) return values.front();
      if (t >= times.back()) return values.back();
      const double s = (t - times[k]) / (times[k + 1] - times[k]);
      return values[k] + s * (values[k + 1] - values[k]);
    }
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
    if (type == Type::Table) {
      // held first value from 0 to times[0], trapezoids between points, held last value after
      const double t0 = std::max(0.0, times.front());
      if (t <= t0) return values.front() * t;
      double sum = values.front() * t0;
      for (size_t k = 0; k + 1 < times.size(); ++k) {
        const double a = std::max(times[k], t0), b = std::min(times[k + 1], t);
        if (b <= a) {
          if (times[k + 1] >= t) break;
          continue;
        }
        sum += 0.5 * (operator()(a) + operator()(b)) * (b - a);
        if (times[k + 1] >= t) return sum;
      }
      return sum + values.back() * (t - std::max(times.back(), t0));
    }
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

 private:
  /// table: the k with times[k] <= t < times[k+1] (clamped to the first and last segments)
  size_t segment(double t) const {
    if (times.size() < 2) return 0;
    const auto it = std::upper_bound(times.begin(), times.end(), t);
    const size_t k = it == times.begin() ? 0 : size_t(it - times.begin()) - 1;
    return std::min(k, times.size() - 2);
  }
};

}  // namespace grip
